// Helpers for the analysis tests: reference files of ../shared/data, temporary directories, frames.
#pragma once
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"

namespace synopset::analysis::test {

namespace fs = std::filesystem;
using PairList = std::vector<std::pair<std::int32_t, std::int32_t>>;

/// shared_data_root() / relative, or DataMissing (the test is skipped): see test_data.hpp.
inline fs::path shared_data(std::string_view relative) {
  return synopset::test::shared_data(relative);
}

/// A fresh directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "synopset-analysis-XXXXXX").string();
    path_ = mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Byte offsets of the `t = ` lines of a trajectory text.
inline std::vector<std::size_t> frame_starts(const std::string& text) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < text.size();
       p = text.find('\n', p) == std::string::npos ? text.size() : text.find('\n', p) + 1)
    if (text.compare(p, 1, "t") == 0) out.push_back(p);
  return out;
}

inline std::string strip_cr(std::string line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
  return line;
}

/// Reads a file of `# frame K` blocks (other `#` lines and blanks skipped): one Block per frame, each
/// data line given to `row(block, line_stream)`.
template <typename Block, typename Row>
std::vector<Block> read_frame_blocks(const fs::path& p, Row row) {
  std::vector<Block> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    line = strip_cr(line);
    if (line.empty()) continue;
    if (line.rfind("# frame", 0) == 0) {
      out.emplace_back();
      continue;
    }
    if (line[0] == '#' || out.empty()) continue;
    std::istringstream s(line);
    row(out.back(), s);
  }
  return out;
}

/// `# frame K` blocks of `i j` lines (hb_truth.txt).
inline std::vector<PairList> read_hb_truth(const fs::path& p) {
  return read_frame_blocks<PairList>(p, [](PairList& pairs, std::istringstream& s) {
    std::int32_t i, j;
    s >> i >> j;
    pairs.emplace_back(i, j);
  });
}

/// hb_energy_pairs.txt: per frame, (i, j) -> E_HB.
inline std::vector<std::map<std::pair<std::int32_t, std::int32_t>, double>> read_hb_energies(
    const fs::path& p) {
  using Energies = std::map<std::pair<std::int32_t, std::int32_t>, double>;
  return read_frame_blocks<Energies>(p, [](Energies& energies, std::istringstream& s) {
    std::int32_t i, j;
    double e;
    s >> i >> j >> e;
    energies[{i, j}] = e;
  });
}

/// A pairs file's `i j` pairs, in file order.
inline PairList read_pairs_file(const fs::path& p) {
  PairList out;
  std::ifstream in(p);
  std::int32_t i, j;
  while (in >> i >> j) out.emplace_back(i, j);
  return out;
}

/// frame_steps.txt (`K STEP` lines, `#` lines skipped): the step of each frame.
inline std::vector<std::int64_t> frame_steps(const fs::path& p) {
  std::vector<std::int64_t> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::int64_t k, step;
    s >> k >> step;
    out.push_back(step);
  }
  return out;
}

/// `S.1.k` -> global index.
inline std::int32_t dance_id(const trajectory::Topology& top, const std::string& token) {
  const auto d1 = token.find('.'), d2 = token.rfind('.');
  const int s = std::stoi(token.substr(0, d1));
  const int k = std::stoi(token.substr(d2 + 1));
  return top.strands.at(s - 1).nucleotides.at(k);
}

/// The `## Bonding_info` section of a .dance file: per `# step N`, (step, sorted global pairs).
inline std::vector<std::pair<std::int64_t, PairList>> read_dance_bonding(const fs::path& p,
                                                                         const trajectory::Topology& top) {
  std::vector<std::pair<std::int64_t, PairList>> out;
  std::ifstream in(p);
  std::string line;
  bool in_section = false;
  while (std::getline(in, line)) {
    line = strip_cr(line);
    if (line.rfind("##", 0) == 0) {
      in_section = line == "## Bonding_info";
      continue;
    }
    if (!in_section || line.empty()) continue;
    if (line.rfind("# step", 0) == 0) {
      out.emplace_back(std::stoll(line.substr(6)), PairList{});
      continue;
    }
    std::istringstream s(line);
    std::string a, b;
    s >> a >> b;
    std::int32_t i = dance_id(top, a), j = dance_id(top, b);
    out.back().second.emplace_back(std::min(i, j), std::max(i, j));
  }
  for (auto& [step, pairs] : out) std::sort(pairs.begin(), pairs.end());
  return out;
}

/// `.SynopBond` rows: per frame, bonded nucleotides per strand.
inline std::vector<std::vector<std::uint32_t>> read_synopbond(const fs::path& p) {
  std::vector<std::vector<std::uint32_t>> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    line = strip_cr(line);
    if (line.empty()) continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream s(line);
    out.emplace_back();
    std::uint32_t v;
    while (s >> v) out.back().push_back(v);
  }
  return out;
}

inline PairList ij(const std::vector<Pair>& pairs) {
  PairList out;
  for (const auto& p : pairs) out.emplace_back(p.i, p.j);
  return out;
}

/// One of the real datasets with a per-frame truth.
struct Dataset {
  std::string name;
  fs::path dir, topology, trajectory;
};

/// The real dataset `name` (snodin-plane-37C or one of oxdna-runs/), or DataMissing.
inline Dataset dataset(const std::string& name) {
  static const std::map<std::string, std::pair<std::string, std::string>> files = {
      {"snodin-plane-37C", {"generated.top", "trajectory_sim_10Frame.dat"}},
      {"duplex20-melt", {"generated.top", "trajectory.dat"}},
      {"hairpin-vmmc", {"initial.top", "trajectory.dat"}},
      {"duplex20-pbc", {"new_generated.top", "trajectory.dat"}},
      {"tetrahedron-25C", {"tetra.top", "trajectory.dat"}},
      {"duplex20-zstd-85C", {"generated.top", "trajectory.zst.dat"}},  // oxDNA's compressed format
  };
  const auto& [top, traj] = files.at(name);
  const fs::path dir = shared_data(name == "snodin-plane-37C" ? name : "oxdna-runs/" + name);
  return {name, dir, dir / top, dir / traj};
}

/// Every real dataset, or DataMissing when one is absent.
inline std::vector<Dataset> all_datasets() {
  std::vector<Dataset> out;
  for (const char* name : {"snodin-plane-37C", "duplex20-melt", "hairpin-vmmc", "duplex20-pbc",
                           "tetrahedron-25C", "duplex20-zstd-85C"})
    out.push_back(dataset(name));
  return out;
}

/// Opens a store with its index cache in `cache`.
inline std::unique_ptr<trajectory::TrajectoryStore> open_store(const fs::path& trajectory, std::size_t n,
                                                               const fs::path& cache) {
  trajectory::StoreOptions o;
  o.cache_dir = cache;
  return trajectory::TrajectoryStore::open(trajectory, n, o);
}

/// Writes frames as an oxDNA trajectory (9 columns, %.17g).
inline void write_trajectory(const fs::path& p, const std::vector<trajectory::Frame>& frames) {
  std::ofstream out(p);
  out.precision(17);
  for (const auto& f : frames) {
    out << "t = " << f.step << "\nb = " << f.box.x << " " << f.box.y << " " << f.box.z << "\nE = 0 0 0\n";
    for (std::size_t i = 0; i < f.size(); ++i)
      out << f.r[i].x << " " << f.r[i].y << " " << f.r[i].z << " " << f.a1[i].x << " " << f.a1[i].y << " "
          << f.a1[i].z << " " << f.a3[i].x << " " << f.a3[i].y << " " << f.a3[i].z << "\n";
  }
}

}  // namespace synopset::analysis::test
