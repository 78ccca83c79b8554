// Loading a dataset for scenes: strand colours, the design structure, the file kinds told by content.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "../net/temp_dir.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/scene/source.hpp"

using namespace synopset;
namespace fs = std::filesystem;
namespace rd = synopset::renderer;

namespace {

const fs::path kTetra = fs::path(SYNOPSET_TRIMMED_RUNS) / "tetrahedron-25C";

scene::SourceFiles tetra_files(const fs::path& design) {
  scene::SourceFiles f;
  f.topology = kTetra / "tetra.top";
  f.trajectory = kTetra / "trajectory.dat";
  f.design = design;
  f.model_dir = kTetra;
  return f;
}

std::shared_ptr<const scene::Source> load(const scene::SourceFiles& files, const fs::path& cache) {
  trajectory::StoreOptions so;
  so.cache_dir = cache;
  std::vector<std::string> warnings;
  return scene::Source::load(files, so, warnings);
}

}  // namespace

TEST_CASE("topology color= is honoured unless it could pass for a status, then one warning names file:line",
          "[scene][colours]") {
  // Strand 1 asks for a blue (kept), strand 2 for the old palette's red #e15759 (replaced), strand 3
  // for the cvd palette's correct green as oxView's integer 0x009e73 = 40563 (replaced), strand 4
  // for nothing (generated).
  const auto top = trajectory::parse_topology(
      "8 4 5->3\nACG color=#3355aa\nGT color=#E15759\n\nAC color=40563\nA\n", "my.top");
  std::vector<std::string> warnings;
  const auto colours = scene::strand_colours(top, "dir/my.top", warnings);
  REQUIRE(colours.size() == 4);
  CHECK(rd::to_hex(colours[0]) == "#3355aa");
  CHECK(colours[1] == rd::strand_colour(1));
  CHECK(colours[2] == rd::strand_colour(2));
  CHECK(colours[3] == rd::strand_colour(3));
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].rfind("dir/my.top:3: strand 2 color=#e15759", 0) == 0);
  CHECK(warnings[1].rfind("dir/my.top:5: strand 3 color=#009e73", 0) == 0);
}

TEST_CASE("a design configuration is told by its content, whatever its file name", "[scene]") {
  // The server took any .dat/.conf/.oxdna design for a configuration and nothing else; the CLI read
  // the content. Now one rule: what load_design recognised.
  testing::TempDir tmp;
  fs::copy_file(kTetra / "design_oxview_tetra.dat", tmp.path() / "design.txt");
  fs::copy_file(kTetra / "designed_pairs.txt", tmp.path() / "pairs.dat");
  const auto conf = load(tetra_files(kTetra / "design_oxview_tetra.dat"), tmp.path() / "cache");
  const auto conf_renamed = load(tetra_files(tmp.path() / "design.txt"), tmp.path() / "cache");
  const auto pairs = load(tetra_files(kTetra / "designed_pairs.txt"), tmp.path() / "cache");
  const auto pairs_renamed = load(tetra_files(tmp.path() / "pairs.dat"), tmp.path() / "cache");
  CHECK(conf->design().source == "configuration");
  CHECK(conf_renamed->design().source == "configuration");
  CHECK(pairs->design().source == "pairs-file");
  CHECK(pairs_renamed->design().source == "pairs-file");
  // The configuration fixes the world frame and the layouts; a pairs file leaves it to the trajectory.
  const auto& c = conf->scene_template();
  CHECK(conf_renamed->scene_template().design_positions == c.design_positions);
  CHECK(pairs_renamed->scene_template().design_positions == pairs->scene_template().design_positions);
  CHECK(pairs->scene_template().design_positions != c.design_positions);
}

TEST_CASE("the design structure fixes the world frame: centred, widest along x, thinnest along z",
          "[scene]") {
  testing::TempDir tmp;
  const auto source = load(tetra_files(kTetra / "design_oxview_tetra.dat"), tmp.path() / "cache");
  const auto& t = source->scene_template();
  REQUIRE(t.design_positions.size() == source->topology().size());
  CHECK(glm::length(rd::centroid(t.design_positions)) < 1e-3f);
  // Principal axes: the spread (second moment) is largest along x and smallest along z.
  glm::dvec3 spread(0.0);
  for (const auto& p : t.design_positions) spread += glm::dvec3(p) * glm::dvec3(p);
  CHECK(spread.x >= spread.y);
  CHECK(spread.y >= spread.z);
  CHECK(t.structure_radius == Approx(rd::bounding_radius(t.design_positions)));
  CHECK(t.strands.size() == source->topology().strand_count());
  CHECK(t.layout3d.strands.size() == t.strands.size());
  CHECK(t.layout2d.strands.size() == t.strands.size());
}

TEST_CASE("a layout file that cannot be used is generated instead, with one warning", "[scene]") {
  testing::TempDir tmp;
  std::ofstream(tmp.path() / "bad.finalShape") << "not a layout\n";
  auto files = tetra_files(kTetra / "designed_pairs.txt");
  files.layout2d = tmp.path() / "bad.finalShape";
  trajectory::StoreOptions so;
  so.cache_dir = tmp.path() / "cache";
  std::vector<std::string> warnings;
  const auto source = scene::Source::load(files, so, warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("generating a 2D layout instead") != std::string::npos);
  CHECK_FALSE(source->scene_template().layout2d.empty());
}

TEST_CASE("a 20000-nt demo without layout files gets a generated 2D layout with no crossing strands",
          "[scene][layout]") {
  // The whole path a dataset without layouts takes (design structure, world frame, generated 3D layout,
  // its front view with lanes, fitting), not only the layout functions on the tile's ideal geometry.
  testing::TempDir tmp;
  demo::DemoOptions o;
  o.nucleotides = 20000;
  o.frames = 3;
  o.kind = demo::Kind::kDisassembly;  // frame 0 is the folded tile
  demo::write_demo(tmp.path() / "demo", o);
  scene::SourceFiles files;
  files.topology = tmp.path() / "demo" / demo::kTopologyFile;
  files.trajectory = tmp.path() / "demo" / demo::kTrajectoryFile;
  files.design = tmp.path() / "demo" / demo::kPairsFile;
  files.model_dir = tmp.path() / "demo";
  const auto source = load(files, tmp.path() / "cache");
  const auto& layout = source->scene_template().layout2d;
  INFO(layout.strands.size() << " strands");
  REQUIRE(layout.strands.size() > 250);
  std::size_t points = 0;
  for (const auto& s : layout.strands) points += s.points.size();
  REQUIRE(points > 2 * layout.strands.size());
  CHECK(rd::count_crossings(layout) == 0);
}
