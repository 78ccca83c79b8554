// The scenes of the one pipeline: what each level is given, centring, the deterministic first camera.
#include <filesystem>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "../net/temp_dir.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/renderer/view.hpp"
#include "synopset/scene/scene_builder.hpp"

using namespace synopset;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const scene::Source> duplex_pbc(const fs::path& cache) {
  // New-format topology, a small box and coordinates outside it: wrapping matters.
  const fs::path dir = fs::path(SYNOPSET_TRIMMED_RUNS) / "duplex20-pbc";
  scene::SourceFiles f;
  f.topology = dir / "new_generated.top";
  f.trajectory = dir / "trajectory.dat";
  f.model_dir = dir;
  trajectory::StoreOptions so;
  so.cache_dir = cache;
  std::vector<std::string> warnings;
  return scene::Source::load(f, so, warnings);
}

renderer::Scene build(const std::shared_ptr<const scene::Source>& source, const scene::View& view) {
  renderer::Scene s;
  scene::SceneBuilder(source).build(view, s);
  return s;
}

bool same_camera(const renderer::Camera& a, const renderer::Camera& b) {
  return a.target == b.target && a.distance == b.distance && a.yaw == b.yaw && a.pitch == b.pitch &&
         a.fov_y_deg == b.fov_y_deg && a.auto_camera == b.auto_camera;
}

}  // namespace

TEST_CASE("levels 1-4 are given the design structure, above 4 the frame centred in the world frame",
          "[scene]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  const auto& t = source->scene_template();
  scene::View view;
  view.frame = 20;
  for (double level : {1.0, 3.0, 4.0}) {
    view.level = level;
    const auto s = build(source, view);
    CHECK(s.positions == t.design_positions);
    CHECK(s.a1.empty());
    CHECK(s.smoothed_backbone.empty());
    CHECK(s.status.size() == source->topology().size());
  }
  for (double level : {4.5, 5.0, 5.5, 6.0, 7.0}) {
    view.level = level;
    const auto s = build(source, view);
    INFO("level " << level);
    REQUIRE(s.positions.size() == source->topology().size());
    CHECK(s.positions != t.design_positions);
    CHECK(glm::length(renderer::centroid(s.positions)) < 1e-3f);
    CHECK(s.a1.size() == s.positions.size());
    CHECK(s.backbone.size() == s.positions.size());
    CHECK(s.smoothed_backbone.empty() == (level >= 6.0));
  }
}

TEST_CASE("pbc none shows the unwrapped frame, center wraps it whole", "[scene]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.frame = 30;
  view.level = 6.0;
  const auto centre = build(source, view);
  view.pbc = analysis::PbcMode::box;
  const auto box = build(source, view);
  view.pbc = analysis::PbcMode::none;
  const auto none = build(source, view);
  // Unwrapped strands are whole, and so is the centred image of a structure smaller than the box: the
  // same shape up to a translation. Wrapped into [0, L) the duplex is cut somewhere.
  float centre_none = 0.0f, centre_box = 0.0f;
  for (std::size_t i = 0; i < centre.positions.size(); ++i) {
    centre_none = std::max(centre_none, glm::distance(centre.positions[i], none.positions[i]));
    centre_box = std::max(centre_box, glm::distance(centre.positions[i], box.positions[i]));
  }
  CHECK(centre_none < 1e-3f);
  CHECK(centre_box > 1.0f);
}

TEST_CASE("a one-shot scene has the deterministic initial camera at every level", "[scene][camera]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.frame = 10;
  view.width = 640;
  view.height = 360;
  for (double level : {1.0, 3.5, 4.5, 5.0, 5.5, 7.0}) {
    view.level = level;
    INFO("level " << level);
    const auto a = build(source, view), b = build(source, view);
    CHECK(same_camera(a.camera, b.camera));
    CHECK(a.camera.auto_camera);
  }
  // A fixed camera starts at the structure's front camera.
  view.auto_camera = false;
  view.level = 5.0;
  const auto fixed = build(source, view);
  const auto front = renderer::front_camera(source->scene_template().structure_radius, 640, 360);
  CHECK(fixed.camera.target == front.target);
  CHECK(fixed.camera.distance == front.distance);
  CHECK_FALSE(fixed.camera.auto_camera);
}

TEST_CASE("the view's palette, quality, size and strand order reach the scene", "[scene]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.palette = renderer::Palette::cvd;
  view.quality = renderer::Quality::interactive;
  view.width = 320;
  view.height = 200;
  view.strand_order = {2, 1};
  const auto s = build(source, view);
  CHECK(s.palette == renderer::Palette::cvd);
  CHECK(s.quality == renderer::Quality::interactive);
  CHECK(s.width == 320);
  CHECK(s.height == 200);
  CHECK(s.strand_order == std::vector<int>{1, 0});
}
