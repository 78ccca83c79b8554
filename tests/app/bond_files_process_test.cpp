// `synopset bonds --bond-analysis / --synopframe / --design-out` run as a process, against a brute-force
// count from oxDNA's own hydrogen-bond lists of the committed oxDNA runs (tests/data/oxdna-runs).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../analysis/test_support.hpp"
#include "run_synopset.hpp"

using namespace synopset::analysis::test;

namespace {

using Result = synopset::testing::ProcessResult;
using Energies = std::map<std::pair<std::int32_t, std::int32_t>, double>;

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

struct Run {
  std::string name, top, traj;
  std::size_t nucleotides;
  PairList design;  ///< as written into the design file
};

PairList duplex_design(std::int32_t shift) {  // i <-> 39 - shift - i
  PairList out;
  for (std::int32_t i = 0; 2 * i < 39 - shift; ++i) out.emplace_back(i, 39 - shift - i);
  return out;
}

std::vector<Run> runs() {
  const fs::path tetra = synopset::test::fixtures("oxdna-runs/tetrahedron-25C");
  return {
      {"duplex20-melt", "generated.top", "trajectory.dat", 40, duplex_design(0)},
      // Misregistered by one: most of oxDNA's pairs become misbonds at a designed lower index.
      {"duplex20-melt", "generated.top", "trajectory.dat", 40, duplex_design(1)},
      {"duplex20-pbc", "new_generated.top", "trajectory.dat", 40, duplex_design(0)},
      {"hairpin-vmmc",
       "initial.top",
       "trajectory.dat",
       18,
       {{0, 17}, {1, 16}, {2, 15}, {3, 14}, {4, 13}, {5, 12}}},
      {"tetrahedron-25C", "tetra.top", "trajectory.dat", 240, read_pairs_file(tetra / "designed_pairs.txt")},
      {"duplex20-zstd-85C", "generated.top", "trajectory.zst.dat", 40, duplex_design(0)},
  };
}

fs::path run_dir(const Run& r) {
  return synopset::test::fixtures("oxdna-runs/" + r.name);
}

void write_pairs_file(const fs::path& p, const PairList& pairs) {
  std::ofstream out(p);
  for (auto [i, j] : pairs) out << i << " " << j << "\n";
}

Result run_bonds(const TempDir& tmp, const Run& r, const fs::path& design, const std::string& extra) {
  const fs::path d = run_dir(r);
  return synopset::testing::run_synopset(
      "bonds " + q(d / r.top) + " " + q(d / r.traj) + " --design " + q(design) + " " + extra, tmp.path());
}

// Runs `bonds` with the run's design written into TMP/design.txt; the run must succeed.
Result run_with_design(const TempDir& tmp, const Run& r, const std::string& extra) {
  write_pairs_file(tmp.path() / "design.txt", r.design);
  const Result res = run_bonds(tmp, r, tmp.path() / "design.txt", extra);
  INFO(r.name << ": " << res.err);
  REQUIRE(res.status == 0);
  return res;
}

// bond_analysis.py's loop, on oxDNA's hb_list of one frame: `designed` is its dict, keyed by the first
// column of a pairs file written lower index first.
std::array<int, 3> tool_counts(const PairList& hb, const std::map<std::int32_t, std::int32_t>& designed) {
  std::array<int, 3> c{0, 0, 0};  // total, correct, incorrect
  for (auto [a, b] : hb) {
    auto it = designed.find(a);
    if (it == designed.end()) continue;
    ++c[0];
    ++c[it->second == b ? 1 : 2];
  }
  return c;
}

// SynopFrame's lines of one frame, from oxDNA's pairs and energies: each nucleotide's lowest-energy
// partner against its design partner.
std::vector<std::string> expected_synopframe(std::size_t n, const PairList& hb, const Energies& energies,
                                             const PairList& design) {
  std::vector<std::int32_t> designed(n, -1), partner(n, -1);
  std::vector<double> best(n, 0.0);
  for (auto [i, j] : design) designed[i] = j, designed[j] = i;
  for (auto [i, j] : hb) {
    const double e = energies.at({i, j});
    for (auto [x, y] : {std::pair{i, j}, std::pair{j, i}})
      if (partner[x] < 0 || e < best[x]) partner[x] = y, best[x] = e;
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (designed[i] < 0)
      out.push_back(partner[i] < 0 ? "1" : "-1");
    else if (partner[i] < 0)
      out.push_back("0");
    else
      out.push_back(partner[i] == designed[i] ? "2 " + std::to_string(partner[i]) : "-2");
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("bonds --bond-analysis equals bond_analysis's count of oxDNA's hb lists in every frame",
          "[bond_files]") {
  int correct = 0, incorrect = 0;
  for (const Run& r : runs()) {
    TempDir tmp;
    const fs::path out = tmp.path() / "bonds.json";
    run_with_design(tmp, r, "--bond-analysis " + q(out));
    const auto j = nlohmann::json::parse(read_text(out));
    const auto truth = read_hb_truth(run_dir(r) / "hb_truth.txt");
    std::map<std::int32_t, std::int32_t> designed;
    for (auto [a, b] : r.design) designed[std::min(a, b)] = std::max(a, b);
    REQUIRE(j["total_bonds"].size() == truth.size());
    REQUIRE(j["correct_bonds"].size() == truth.size());
    REQUIRE(j["incorrect_bonds"].size() == truth.size());
    for (std::size_t f = 0; f < truth.size(); ++f) {
      INFO("frame " << f);
      const auto c = tool_counts(truth[f], designed);
      CHECK(j["total_bonds"][f] == c[0]);
      CHECK(j["correct_bonds"][f] == c[1]);
      CHECK(j["incorrect_bonds"][f] == c[2]);
      correct += c[1];
      incorrect += c[2];
    }
    const auto steps = frame_steps(run_dir(r) / "frame_steps.txt");
    const auto& meta = j["meta"];
    CHECK(meta["to"] == truth.size());
    CHECK(meta["steps"] == nlohmann::json::array({steps.front(), steps.back()}));
    CHECK(meta["design_source"] == "pairs-file");
    CHECK(meta["designed_pairs"] == r.design.size());
    CHECK(meta["model"] == (r.name == "hairpin-vmmc" ? "oxdna1" : "oxdna2"));
    CHECK(meta["dataset"] == (run_dir(r) / r.traj).string());
  }
  CHECK(correct > 0);  // both kinds are exercised
  CHECK(incorrect > 0);
}

TEST_CASE("bonds --synopframe gives SynopFrame's codes from oxDNA's pairs and energies in every frame",
          "[bond_files]") {
  std::set<std::string> codes;
  for (const Run& r : runs()) {
    if (!fs::exists(run_dir(r) / "hb_energy_pairs.txt")) continue;  // the zstd run has no energies
    TempDir tmp;
    const fs::path out = tmp.path() / "status.txt";
    run_with_design(tmp, r, "--synopframe " + q(out));
    const auto truth = read_hb_truth(run_dir(r) / "hb_truth.txt");
    const auto energies = read_hb_energies(run_dir(r) / "hb_energy_pairs.txt");
    const auto steps = frame_steps(run_dir(r) / "frame_steps.txt");
    const auto got = lines_of(read_text(out));
    REQUIRE(got.size() == truth.size() * (r.nucleotides + 1));
    for (std::size_t f = 0; f < truth.size(); ++f) {
      INFO("frame " << f);
      const std::size_t at = f * (r.nucleotides + 1);
      CHECK(got[at] == "t = " + std::to_string(steps[f]));
      const auto expected = expected_synopframe(r.nucleotides, truth[f], energies[f], r.design);
      for (std::size_t i = 0; i < r.nucleotides; ++i) {
        INFO("nucleotide " << i);
        CHECK(got[at + 1 + i] == expected[i]);
        codes.insert(expected[i].substr(0, expected[i].find(' ')));
      }
    }
  }
  CHECK(codes == std::set<std::string>{"2", "-2", "-1", "1", "0"});  // all five statuses met
}

TEST_CASE("a design pairs file in reversed index order gives identical output, --design-out lower first",
          "[bond_files]") {
  const Run r = runs()[4];  // the tetrahedron
  TempDir tmp;
  PairList reversed;
  for (auto it = r.design.rbegin(); it != r.design.rend(); ++it) reversed.emplace_back(it->second, it->first);
  write_pairs_file(tmp.path() / "forward.txt", r.design);
  write_pairs_file(tmp.path() / "reversed.txt", reversed);
  std::map<std::string, std::string> outputs[2];
  for (int k = 0; k < 2; ++k) {
    const std::string tag = k == 0 ? "forward" : "reversed";
    const fs::path base = tmp.path() / tag;
    const Result res =
        run_bonds(tmp, r, tmp.path() / (tag + ".txt"),
                  "--format json --bond-analysis " + q(base.string() + ".json") + " --synopframe " +
                      q(base.string() + ".status") + " --design-out " + q(base.string() + ".pairs"));
    INFO(res.err);
    REQUIRE(res.status == 0);
    outputs[k] = {{"stdout", res.out},
                  {"bond_analysis", read_text(base.string() + ".json")},
                  {"synopframe", read_text(base.string() + ".status")},
                  {"design_out", read_text(base.string() + ".pairs")}};
  }
  for (const auto& [what, text] : outputs[0]) {
    INFO(what);
    CHECK(!text.empty());
    CHECK(text == outputs[1].at(what));
  }
  // Written lower index first, sorted: the tetrahedron's designed_pairs.txt exactly.
  CHECK(outputs[1].at("design_out") == read_text(run_dir(r) / "designed_pairs.txt"));
}

TEST_CASE("bonds refuses an unwritable bond file before computing anything", "[bond_files]") {
  const Run r = runs()[0];
  TempDir tmp;
  write_pairs_file(tmp.path() / "design.txt", r.design);
  for (const char* option : {"--bond-analysis", "--synopframe", "--design-out"}) {
    const fs::path bad = tmp.path() / "no-such-dir" / "out.txt";
    const Result res = run_bonds(tmp, r, tmp.path() / "design.txt", std::string(option) + " " + q(bad));
    INFO(option << ": " << res.err);
    CHECK(res.status == 1);
    CHECK(res.err.find(bad.string() + ":0: cannot write") != std::string::npos);
    CHECK(res.out.empty());
  }
}

TEST_CASE("a misbond at the higher member of a design pair: two incorrect nucleotides, no incorrect bond",
          "[bond_files]") {
  const Run r =
      runs()[5];  // duplex20-zstd-85C: frame 88 has the intra-strand pair 20-25 (designed 19-20, 14-25)
  TempDir tmp;
  const fs::path json_out = tmp.path() / "b.json", status_out = tmp.path() / "s.txt";
  run_with_design(tmp, r, "--bond-analysis " + q(json_out) + " --synopframe " + q(status_out));
  const auto truth = read_hb_truth(run_dir(r) / "hb_truth.txt");
  REQUIRE(std::count(truth[88].begin(), truth[88].end(), std::pair<std::int32_t, std::int32_t>{20, 25}) == 1);
  const auto j = nlohmann::json::parse(read_text(json_out));
  CHECK(j["incorrect_bonds"][88] == 0);
  CHECK(j["total_bonds"][88] == truth[88].size() - 1);
  const auto lines = lines_of(read_text(status_out));
  const std::size_t at = 88 * (r.nucleotides + 1);
  CHECK(lines[at + 1 + 20] == "-2");
  CHECK(lines[at + 1 + 25] == "-2");
}
