// The demo generator: tile geometry, oxDNA's pairing criterion on its frames (the analysis
// code, checked against oxDNA's own pair lists), the written files, determinism.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include <glm/geometric.hpp>

#include "../trajectory/test_util.hpp"
#include "synopset/analysis/design.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

using namespace synopset;
using synopset::test::read_file;
using synopset::test::TempDir;

namespace {

trajectory::Frame to_frame(const std::vector<demo::Nucleotide>& nts, double box) {
  trajectory::Frame f;
  f.resize(nts.size());
  f.box = glm::dvec3(box);
  f.columns = 15;
  for (std::size_t i = 0; i < nts.size(); ++i) {
    f.r[i] = nts[i].r;
    f.a1[i] = nts[i].a1;
    f.a3[i] = nts[i].a3;
  }
  return f;
}

// The topology the demo writes, read back with the real parser.
trajectory::Topology demo_topology(const demo::Tile& tile, const TempDir& dir) {
  demo::DemoOptions o;
  o.nucleotides = tile.size();
  o.frames = 1;
  demo::write_demo(dir.path(), o);
  return trajectory::read_topology(dir / demo::kTopologyFile);
}

std::set<std::pair<int, int>> pair_set(const std::vector<analysis::Pair>& pairs) {
  std::set<std::pair<int, int>> s;
  for (const auto& p : pairs) s.insert({p.i, p.j});
  return s;
}

std::set<std::pair<int, int>> design_pairs(const demo::Tile& tile) {
  std::set<std::pair<int, int>> s;
  for (std::size_t i = 0; i < tile.size(); ++i)
    if (tile.partner()[i] > static_cast<int>(i)) s.insert({static_cast<int>(i), tile.partner()[i]});
  return s;
}

}  // namespace

TEST_CASE("tile of 768 nucleotides: a scaffold of 384 and 12 staples of 32", "[demo]") {
  const demo::Tile tile(768);
  REQUIRE(tile.size() == 768);
  REQUIRE(tile.strands().size() == 13);
  CHECK(tile.strands()[0].second == 384);
  for (std::size_t s = 1; s < 13; ++s) CHECK(tile.strands()[s].second == 32);
  for (std::size_t i = 0; i < tile.size(); ++i) {
    const int j = tile.partner()[i];
    REQUIRE(j >= 0);
    CHECK(tile.partner()[static_cast<std::size_t>(j)] == static_cast<int>(i));
    CHECK((tile.strand_of()[i] == 0) != (tile.strand_of()[static_cast<std::size_t>(j)] == 0));
  }
  // Other sizes round to the layout.
  CHECK(demo::Tile(100000).size() % 64 == 0);
  CHECK(demo::Tile(100000).size() > 90000);
  CHECK(demo::Tile(10).size() == 64);
}

TEST_CASE("ideal design: consecutive rows are B-DNA neighbours, design pairs are exactly oxDNA's pairs",
          "[demo]") {
  const demo::Tile tile(768);
  TempDir dir;
  const trajectory::Topology top = demo_topology(tile, dir);
  REQUIRE(top.size() == tile.size());
  const auto& d = tile.design();
  for (std::size_t i = 0; i + 1 < d.size(); ++i) {
    if (tile.strand_of()[i] != tile.strand_of()[i + 1] || tile.sites()[i].helix != tile.sites()[i + 1].helix)
      continue;
    // Rows run 3'->5': the next row sits one rise further along a3, a1 turned by +34.8 deg about a3.
    CHECK(glm::dot(d[i + 1].r - d[i].r, d[i].a3) == Approx(0.39));
    CHECK(glm::dot(glm::cross(d[i].a1, d[i + 1].a1), d[i].a3) ==
          Approx(std::sin(34.8 * 3.14159265358979 / 180)));
  }
  const trajectory::Frame f = to_frame(d, 100.0);
  const auto pairs = analysis::find_pairs(top, f);
  CHECK(pair_set(pairs) == design_pairs(tile));
  for (const auto& p : pairs) CHECK(p.energy < -0.8);
}

TEST_CASE("scripted frames: bound domains are paired by oxDNA's criterion, gone domains are not", "[demo]") {
  const demo::Tile tile(768);
  TempDir dir;
  const trajectory::Topology top = demo_topology(tile, dir);
  const auto design = design_pairs(tile);
  for (demo::Kind kind : {demo::Kind::kAssembly, demo::Kind::kDisassembly}) {
    const std::size_t frames = 400;
    const demo::Script script(tile, frames, kind, 7);
    std::vector<demo::Nucleotide> nts;
    for (std::size_t fr :
         {std::size_t{0}, std::size_t{100}, std::size_t{200}, std::size_t{300}, frames - 1}) {
      double attached = 0;
      script.frame(fr, nts, attached);
      const auto found = pair_set(analysis::find_pairs(top, to_frame(nts, script.box())));
      std::size_t bound_domains = 0;
      for (std::int32_t s = 1; s < static_cast<std::int32_t>(tile.strands().size()); ++s)
        for (int dom = 0; dom < 2; ++dom) {
          const bool bound = script.attached(s, dom, fr);
          // Is it bound at least 12 frames from now and before (so not in the middle of a change)?
          const bool settled_free = !bound && !script.attached(s, dom, fr >= 12 ? fr - 12 : 0) &&
                                    !script.attached(s, dom, std::min(frames - 1, fr + 12));
          bound_domains += bound;
          const auto [first, length] = tile.strands()[static_cast<std::size_t>(s)];
          for (int k = dom * 16; k < dom * 16 + 16; ++k) {
            const int i = first + k, j = tile.partner()[static_cast<std::size_t>(i)];
            const bool paired = found.count({std::min(i, j), std::max(i, j)}) > 0;
            if (bound) CHECK(paired);
            if (settled_free) CHECK_FALSE(paired);
          }
        }
      CHECK(attached == Approx(bound_domains / 24.0));
      for (const auto& p : found) CHECK(design.count(p) == 1);  // no stray pairs
    }
    // Assembly ends assembled, disassembly ends apart.
    double attached_first = 0, attached_last = 0;
    script.frame(0, nts, attached_first);
    script.frame(frames - 1, nts, attached_last);
    if (kind == demo::Kind::kAssembly) {
      CHECK(attached_first == 0);
      CHECK(attached_last == 1);
    } else {
      CHECK(attached_first == 1);
      CHECK(attached_last == 0);
    }
  }
}

TEST_CASE("write_demo: files the readers accept, deterministic per seed", "[demo]") {
  TempDir a, b, c;
  demo::DemoOptions o;
  o.nucleotides = 300;
  o.frames = 40;
  o.kind = demo::Kind::kDisassembly;
  o.seed = 3;
  o.budget = std::make_shared<parallel::ThreadBudget>(2);
  const demo::DemoResult r = demo::write_demo(a.path(), o);
  CHECK(r.frames == 40);
  CHECK(r.nucleotides % 64 == 0);
  const auto top = trajectory::read_topology(a / demo::kTopologyFile);
  REQUIRE(top.size() == r.nucleotides);
  CHECK(top.strand_count() == r.strands);
  trajectory::StoreOptions so;
  so.cache_dir = a / "cache";
  auto store = trajectory::TrajectoryStore::open(a / demo::kTrajectoryFile, top.size(), so);
  REQUIRE(store->frame_count() == 40);
  CHECK(store->columns() == 15);
  CHECK(store->step(0) == 1000);
  CHECK(store->step(39) == 40000);
  CHECK(store->tail_warning().empty());
  CHECK_NOTHROW(store->validate());
  CHECK(std::filesystem::file_size(a / demo::kTrajectoryFile) == r.trajectory_bytes);
  // The design as the analysis loader reads it: a pairs file, every nucleotide designed.
  const auto design = analysis::load_design(a / demo::kPairsFile, top);
  CHECK(design.source == "pairs-file");
  CHECK(design.pairs().size() == top.size() / 2);
  // Layouts: one line per strand, ids 1..S.
  for (const char* name : {demo::kLayout2dFile, demo::kLayout3dFile}) {
    std::istringstream in(read_file(a / name));
    std::string line;
    std::size_t lines = 0;
    while (std::getline(in, line)) {
      CHECK(std::stoul(line.substr(0, line.find('\t'))) == ++lines);
      std::size_t fields = 0;
      for (char ch : line) fields += ch == '\t';
      CHECK(fields % 4 == 0);
    }
    CHECK(lines == r.strands);
  }
  CHECK(std::filesystem::exists(a / demo::kManifestFile));
  // Same options, one thread or seven: the same bytes. Another seed: other bytes.
  for (int threads : {1, 7}) {
    o.budget = std::make_shared<parallel::ThreadBudget>(threads);
    demo::write_demo(b.path(), o);
    CHECK(read_file(a / demo::kTrajectoryFile) == read_file(b / demo::kTrajectoryFile));
  }
  o.seed = 4;
  demo::write_demo(c.path(), o);
  CHECK(read_file(a / demo::kTrajectoryFile) != read_file(c / demo::kTrajectoryFile));
  CHECK(read_file(a / demo::kTopologyFile) == read_file(c / demo::kTopologyFile));
}
