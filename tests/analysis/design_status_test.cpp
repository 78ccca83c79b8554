// Design kinds (SPEC §2) and the five statuses (SPEC §3).
#include <catch2/catch.hpp>
#include <fstream>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

const fs::path tetra_dir() {
  return shared_data("oxdna-runs/tetrahedron-25C");
}

}  // namespace

TEST_CASE("pairs file: the tetrahedron's designed_pairs.txt", "[design]") {
  const tr::Topology top = tr::read_topology(tetra_dir() / "tetra.top");
  const Design d = load_design(tetra_dir() / "designed_pairs.txt", top);
  CHECK(d.source == "pairs-file");
  const auto expected = read_pairs_file(tetra_dir() / "designed_pairs.txt");
  REQUIRE(expected.size() == 120);
  CHECK(d.pairs() == expected);
  for (auto [i, j] : expected) CHECK((d.partner[i] == j && d.partner[j] == i));
  std::uint32_t designed = 0;
  for (auto n : d.designed_per_strand(top)) designed += n;
  CHECK(designed == 240);
}

TEST_CASE("design configuration: the pairs computed from design_oxview_tetra.dat are the designed ones",
          "[design]") {
  const tr::Topology top = tr::read_topology(tetra_dir() / "tetra.top");
  const Design d = load_design(tetra_dir() / "design_oxview_tetra.dat", top);
  CHECK(d.source == "configuration");
  CHECK(d.pairs() == read_pairs_file(tetra_dir() / "designed_pairs.txt"));
}

TEST_CASE(".dance target section: Snodin's plane", "[design]") {
  const fs::path dir = shared_data("snodin-plane-37C");
  const tr::Topology top = tr::read_topology(dir / "generated.top");
  const Design d = load_design(dir / "sim_10Frame.dance", top);
  CHECK(d.source == "dance");
  CHECK(d.partner[31] == 384);  // `1.1.31 2.1.0`
  CHECK(d.partner[384] == 31);
  // The target section has 384 lines: every staple nucleotide is designed to the scaffold.
  CHECK(d.pairs().size() == 384);
  const auto per_strand = d.designed_per_strand(top);
  CHECK(per_strand[0] == 384);
  for (std::size_t s = 1; s < per_strand.size(); ++s) CHECK(per_strand[s] == 32);
}

TEST_CASE("inferred design: the frame with most pairs among the first and last 1 %", "[design]") {
  TempDir tmp;
  const fs::path dir = shared_data("oxdna-runs/duplex20-pbc");
  const tr::Topology top = tr::read_topology(dir / "new_generated.top");
  auto store = open_store(dir / "trajectory.dat", top.size(), tmp.path());
  const Design d = infer_design(*store, top);
  // 300 frames: candidates 0..2 and 297..299.
  REQUIRE(d.source.rfind("inferred:frame ", 0) == 0);
  const int frame = std::stoi(d.source.substr(15));
  CHECK((frame <= 2 || frame >= 297));
  const auto truth = read_hb_truth(dir / "hb_truth.txt");
  std::size_t most = 0;
  for (int f : {0, 1, 2, 297, 298, 299}) most = std::max(most, truth[f].size());
  CHECK(truth[frame].size() == most);
  // Its designed partners are i <-> 39 - i (README), so every inferred pair must be one of those.
  REQUIRE(!d.pairs().empty());
  for (auto [i, j] : d.pairs()) CHECK(j == 39 - i);
}

TEST_CASE("structure_frame: the inferred design's frame, else the candidate with most designed pairs",
          "[design]") {
  // The hairpin's stem closes at frame 204 of 300 (an assembly): frame 0 is open, the last frames
  // closed. A design given as pairs must take its structure from a closed frame, not from frame 0.
  TempDir tmp;
  const fs::path dir = shared_data("oxdna-runs/hairpin-vmmc");
  const tr::Topology top = tr::read_topology(dir / "initial.top");
  auto store = open_store(dir / "trajectory.dat", top.size(), tmp.path());
  PairingSettings settings;
  settings.model = Model::oxdna1;
  const Design inferred = infer_design(*store, top, settings);
  const std::size_t n = std::stoul(inferred.source.substr(15));
  CHECK(structure_frame(inferred, *store, top, settings) == n);
  Design given = inferred;
  given.source = "pairs-file";
  const std::size_t f = structure_frame(given, *store, top, settings);
  CHECK(f >= 297);
  const auto truth = read_hb_truth(dir / "hb_truth.txt");
  CHECK(!truth[f].empty());
  CHECK(truth[0].size() < truth[f].size());
  CHECK(design_candidate_frames(300) == std::vector<std::size_t>{0, 1, 2, 297, 298, 299});
  CHECK(design_candidate_frames(1) == std::vector<std::size_t>{0});
}

TEST_CASE("design files with errors name file and line", "[design]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(tetra_dir() / "tetra.top");
  const auto p = tmp.path() / "pairs.txt";
  std::ofstream(p) << "0 10\r\n1 11\r\n\r\n2 x\n";
  CHECK_THROWS_WITH(load_design(p, top), Catch::Contains("pairs.txt:4:"));
  std::ofstream(p, std::ios::trunc) << "0 10\n1 240\n";
  CHECK_THROWS_WITH(load_design(p, top), Catch::Contains("pairs.txt:2:") && Catch::Contains("out of range"));
  std::ofstream(p, std::ios::trunc) << "0 10\n# comment\n0 11\n";
  CHECK_THROWS_WITH(load_design(p, top),
                    Catch::Contains("pairs.txt:3:") && Catch::Contains("already paired"));
  std::ofstream(p, std::ios::trunc) << "\n";
  CHECK_THROWS_AS(load_design(p, top), AnalysisError);
  const auto dance = tmp.path() / "x.dance";
  std::ofstream(dance)
      << "## Header\n## Target_bonding_configuration\n1.1.0\t2.1.0\n9.1.0\t1.1.1\n## Bonding_info\n";
  CHECK_THROWS_WITH(load_design(dance, top), Catch::Contains("x.dance:4:") && Catch::Contains("strand 9"));
  const auto conf = tmp.path() / "design.dat";
  std::ofstream(conf) << "t = 0\nb = 10 10 10\nE = 0 0 0\n0 0 0 1 0 0 0 0 1\n";
  CHECK_THROWS_AS(load_design(conf, top), tr::ParseError);
  CHECK_THROWS_AS(load_design(tmp.path() / "missing.txt", top), AnalysisError);
}

TEST_CASE("the five statuses, partner is the lowest-energy pair, misbonds count for both", "[status]") {
  // 8 nucleotides on two strands; design 0-7, 1-6, 2-5; 3 and 4 have no design partner.
  const tr::Topology top = tr::parse_topology("8 2 5->3\nACGT\nACGT\n", "t.top");
  const Design d = design_from_pairs(top, {{0, 7}, {1, 6}, {2, 5}}, "pairs-file");
  // 0-7 correct. 1-5 is a misbond: both incorrect (whichever index is lower). 6 is in pairs with 1
  // (-0.3) and 2 (-0.2): its lowest is 1, its design partner -> correct, although 1's own lowest is 5.
  // 2's only pair is with 6 -> incorrect. 3-4 have no design partner -> single_bonded.
  const std::vector<Pair> pairs = {{0, 7, -0.9}, {1, 5, -0.5}, {1, 6, -0.3}, {2, 6, -0.2}, {3, 4, -0.4}};
  const auto st = compute_status(top, d, pairs);
  REQUIRE(st.size() == 8);
  CHECK(st[0] == Status::correct);
  CHECK(st[7] == Status::correct);
  CHECK(st[1] == Status::incorrect);  // its lowest is 5, not its design partner 6
  CHECK(st[5] == Status::incorrect);  // bonded to 1, design partner is 2
  CHECK(st[6] == Status::correct);
  CHECK(st[2] == Status::incorrect);
  CHECK(st[3] == Status::single_bonded);
  CHECK(st[4] == Status::single_bonded);
  const auto st2 = compute_status(top, d, {{1, 6, -0.3}});
  CHECK(st2[1] == Status::correct);
  CHECK(st2[6] == Status::correct);
  CHECK(st2[0] == Status::unbonded);
  CHECK(st2[3] == Status::single);
  StrandCounts c;
  count_strands_into(top, st, pairs, c);
  CHECK(c.bonded == std::vector<std::uint32_t>{4, 4});
  CHECK(c.correct == std::vector<std::uint32_t>{1, 2});
  CHECK(c.inter == std::vector<std::uint32_t>{4, 4});  // every pair joins the two strands
  count_strands_into(top, compute_status(top, d, {{0, 2, -0.5}}), {{0, 2, -0.5}}, c);  // intra-strand
  CHECK(c.bonded == std::vector<std::uint32_t>{2, 0});
  CHECK(c.inter == std::vector<std::uint32_t>{0, 0});
  CHECK(to_string(Status::single_bonded) == "single_bonded");
}

TEST_CASE("blank lines in design files: blanks-only, CRLF and lone-CR lines, true line numbers", "[design]") {
  TempDir tmp;
  const tr::Topology top = tr::parse_topology("4 2\n1 A -1 1\n1 A 0 -1\n2 T -1 3\n2 T 2 -1\n", "d.top");
  const auto p = tmp.path() / "pairs.txt";
  // One line splitting for every reader (SPEC §2): a lone CR ends a line as in topologies and frames.
  std::ofstream(p) << "\n \t\r\n0 3\r1 2\r\n\t\n";
  const Design d = load_design(p, top);
  CHECK(d.pairs() == std::vector<std::pair<std::int32_t, std::int32_t>>{{0, 3}, {1, 2}});
  std::ofstream(p, std::ios::trunc) << "0 3\r\r \t\r1 x\n";
  CHECK_THROWS_WITH(load_design(p, top), Catch::Contains("pairs.txt:4:"));
}

TEST_CASE(
    "count_design_pairs counts as bond_analysis: once per pair, at a lower index that has a design partner",
    "[status]") {
  const tr::Topology top = tr::parse_topology("12 2 5->3\nACGTACGTAC\nGT\n", "c.top");
  // Design 0-9, 1-8 and 3-6, written in both orders.
  const Design d = design_from_pairs(top, {{0, 9}, {8, 1}, {6, 3}}, "pairs-file");
  const std::vector<Pair> pairs = {
      {0, 9, -1.0},   // correct
      {1, 7, -1.0},   // incorrect: 1's partner is 8 (once, not once per nucleotide)
      {2, 10, -1.0},  // 2 has no design partner: not counted
      {3, 11, -1.0},  // incorrect: 3's partner is 6
      {6, 8, -1.0},   // 6 is the higher member of 3-6: not counted (the tool's key is 3)
  };
  const DesignPairCounts c = count_design_pairs(d, pairs);
  CHECK(c.correct == 1);
  CHECK(c.incorrect == 2);
  CHECK(c.total == 3);
  // SynopSet's own counts differ: every nucleotide of a misbond is incorrect or single_bonded.
  const auto status = compute_status(top, d, pairs);
  CHECK(status[7] == Status::single_bonded);
  CHECK(status[8] == Status::incorrect);
  CHECK(count_design_pairs(d, {}).total == 0);
}

TEST_CASE("synopframe_code gives SynopFrame's five codes", "[status]") {
  CHECK(synopframe_code(Status::correct) == 2);
  CHECK(synopframe_code(Status::incorrect) == -2);
  CHECK(synopframe_code(Status::single_bonded) == -1);
  CHECK(synopframe_code(Status::single) == 1);
  CHECK(synopframe_code(Status::unbonded) == 0);
}
