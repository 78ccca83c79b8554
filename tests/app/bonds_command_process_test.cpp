// `synopset bonds` run as a process: CSV, JSON and --pairs-out against the real datasets' truth.
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../analysis/test_support.hpp"
#include "run_synopset.hpp"

using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

using Result = synopset::testing::ProcessResult;

Result run_bonds(const TempDir& tmp, const std::string& args) {
  return synopset::testing::run_synopset("bonds " + args, tmp.path());
}

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

// --pairs-out text -> per frame (step, pairs).
std::vector<std::pair<std::int64_t, PairList>> read_pairs_out(const fs::path& p) {
  std::vector<std::pair<std::int64_t, PairList>> out;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# step ", 0) == 0) {
      out.emplace_back(std::stoll(line.substr(7)), PairList{});
      continue;
    }
    std::istringstream s(line);
    std::int32_t i, j;
    s >> i >> j;
    out.back().second.emplace_back(i, j);
  }
  return out;
}

}  // namespace

TEST_CASE("bonds CSV on the Snodin sample equals sim_10Frame.SynopBond", "[bonds_command]") {
  TempDir tmp;
  const fs::path d = shared_data("snodin-plane-37C");
  const Result r = run_bonds(tmp, q(d / "generated.top") + " " + q(d / "trajectory_sim_10Frame.dat") +
                                      " --design " + q(d / "sim_10Frame.dance"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  CHECK(line == "frame,step,s1,s2,s3,s4,s5,s6,s7,s8,s9,s10,s11,s12,s13");
  const auto truth = read_synopbond(d / "sim_10Frame.SynopBond");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::ostringstream expected;
    expected << rows << "," << (rows + 1) * 1000;
    for (auto v : truth.at(rows)) expected << "," << v;
    CHECK(line == expected.str());
    ++rows;
  }
  CHECK(rows == 10);
}

TEST_CASE("bonds JSON has the documented shape, correct never exceeds bonded", "[bonds_command]") {
  TempDir tmp;
  const fs::path d = shared_data("oxdna-runs/tetrahedron-25C");
  const Result r = run_bonds(tmp, q(d / "tetra.top") + " " + q(d / "trajectory.dat") +
                                      " --format json --design " + q(d / "designed_pairs.txt"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["strands"] == 4);
  CHECK(j["strand_lengths"] == nlohmann::json::array({60, 60, 60, 60}));
  CHECK(j["design_source"] == "pairs-file");
  REQUIRE(j["frames"].size() == 200);
  const auto truth = read_hb_truth(d / "hb_truth.txt");
  for (std::size_t f = 0; f < 200; ++f) {
    const auto& row = j["frames"][f];
    CHECK(row["frame"] == f);
    std::uint32_t bonded = 0;
    for (std::size_t s = 0; s < 4; ++s) {
      CHECK(row["correct"][s].get<int>() <= row["bonded"][s].get<int>());
      bonded += row["bonded"][s].get<std::uint32_t>();
    }
    // "113-120 pairs per frame, all designed": each pair bonds two nucleotides
    CHECK(bonded == 2 * truth[f].size());
  }
}

TEST_CASE("bonds --pairs-out equals hb_truth on every run, model from the input file", "[bonds_command]") {
  for (const auto& d : all_datasets()) {
    TempDir tmp;
    const fs::path pairs = tmp.path() / "pairs.txt";
    const Result r = run_bonds(tmp, q(d.topology) + " " + q(d.trajectory) + " --pairs-out " + q(pairs));
    INFO(d.name << ": " << r.err);
    REQUIRE(r.status == 0);
    const auto got = read_pairs_out(pairs);
    const auto truth = read_hb_truth(d.dir / "hb_truth.txt");
    REQUIRE(got.size() == truth.size());
    for (std::size_t f = 0; f < truth.size(); ++f) {
      INFO("frame " << f);
      REQUIRE(got[f].second == truth[f]);
    }
  }
}

TEST_CASE("bonds reports bad input as file:line and exits 1", "[bonds_command]") {
  TempDir tmp;
  const fs::path d = shared_data("snodin-plane-37C");
  Result r = run_bonds(tmp, q(d / "generated.top") + " " + q(d / "trajectory_sim_10Frame.dat") +
                                " --design " + q(tmp.path() / "nope.txt"));
  CHECK(r.status == 1);
  CHECK(r.err.find("nope.txt:0:") != std::string::npos);
  const fs::path bad = tmp.path() / "bad_pairs.txt";
  std::ofstream(bad) << "0 415\n1 x\n";
  r = run_bonds(tmp,
                q(d / "generated.top") + " " + q(d / "trajectory_sim_10Frame.dat") + " --design " + q(bad));
  CHECK(r.status == 1);
  CHECK(r.err.find("bad_pairs.txt:2:") != std::string::npos);
  r = run_bonds(tmp, q(d / "generated.top") + " " + q(d / "trajectory_sim_10Frame.dat") + " --model oxdna3");
  CHECK(r.status != 0);
  r = run_bonds(
      tmp, q(shared_data("oxdna-runs/hairpin-vmmc/initial.top")) + " " + q(d / "trajectory_sim_10Frame.dat"));
  CHECK(r.status == 1);
  CHECK(!r.err.empty());
}
