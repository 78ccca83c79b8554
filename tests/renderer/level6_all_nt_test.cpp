// All-NT geometry (pure): instance counts, base colours only near the camera, growth from the backbone.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "level5_scene_fixture.hpp"
#include "level6_all_nt.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/view.hpp"

using namespace synopset;
using namespace synopset::renderer;

namespace {
View view_at(const Scene& scene, float distance) {
  Camera c = fit_camera(scene.camera, scene.positions, 16.0f / 9.0f);
  c.distance = distance;
  return make_view(c, 1280, 720, 30.0f);
}
}  // namespace

TEST_CASE("All-NT: one backbone sphere, base ellipsoid and stick per nucleotide", "[allnt]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  const Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  DrawLayer layer;
  const AllNtCounts n = append_all_nt(scene, view_at(scene, 60.0f), 1.0f, layer);
  CHECK(n.backbone_spheres == 40);
  CHECK(n.base_ellipsoids == 40);
  CHECK(n.base_sticks == 40);
  CHECK(n.backbone_sticks == 38);  // two strands of 20, no crossing
  REQUIRE(layer.meshes.size() == 2);
  CHECK(layer.spheres.size() == 40);              // backbone spheres
  CHECK(layer.meshes[0].instances.size() == 40);  // base ellipsoids
  CHECK(layer.meshes[1].instances.size() == 78);  // 38 backbone + 40 base sticks
}

TEST_CASE("All-NT: base type colours appear only near the camera", "[allnt]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  scene.status.assign(scene.size(), Status::correct);
  const AllNtStyle style;
  DrawLayer far_layer, near_layer;
  const AllNtCounts far =
      append_all_nt(scene, view_at(scene, style.base_colour_distance * 3.0f), 1.0f, far_layer);
  const AllNtCounts near =
      append_all_nt(scene, view_at(scene, style.base_colour_distance * 0.4f), 1.0f, near_layer);
  CHECK(far.base_coloured == 0);
  CHECK(near.base_coloured > 0);
  // Sticks keep the status colour even close up.
  const Rgba8 green = pack_rgba(status_colour(Status::correct, Palette::standard));
  std::size_t green_sticks = 0;
  for (const auto& inst : near_layer.meshes[1].instances) green_sticks += inst.colour == green ? 1 : 0;
  CHECK(green_sticks == near.base_sticks);
  std::size_t base_col = 0;
  for (const auto& inst : near_layer.meshes[0].instances)
    for (Base b : {Base::A, Base::C, Base::G, Base::T})
      base_col += inst.colour == pack_rgba(base_colour(b)) ? 1 : 0;
  CHECK(base_col == near.base_coloured);
}

TEST_CASE("All-NT: growth 0 puts every base on its backbone site", "[allnt][transition]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  const Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  const View view = view_at(scene, 60.0f);
  DrawLayer tiny, full;
  append_all_nt(scene, view, 1e-4f, tiny);
  append_all_nt(scene, view, 1.0f, full);
  float max_off = 0.0f, min_full = 1e9f;
  REQUIRE(tiny.spheres.size() == tiny.meshes[0].instances.size());
  for (std::size_t i = 0; i < tiny.spheres.size(); ++i) {
    const glm::vec3 b(tiny.spheres[i].centre_radius);
    const glm::vec3 e(tiny.meshes[0].instances[i].model[3]);
    const glm::vec3 ef(full.meshes[0].instances[i].model[3]);
    max_off = std::max(max_off, glm::distance(b, e));
    min_full = std::min(min_full, glm::distance(b, ef));
  }
  CHECK(max_off < 1e-3f);
  CHECK(min_full > 0.3f);
}

TEST_CASE("All-NT: coarse meshes only while every ellipsoid is a few pixels across", "[allnt]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  const Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  // 1280x720 at 30 degrees: from 2000 units a base is well under a pixel, from 10 units dozens.
  DrawLayer far_layer, near_layer;
  append_all_nt(scene, view_at(scene, 2000.0f), 1.0f, far_layer);
  append_all_nt(scene, view_at(scene, 10.0f), 1.0f, near_layer);
  REQUIRE(far_layer.meshes.size() == 2);
  REQUIRE(near_layer.meshes.size() == 2);
  CHECK(far_layer.meshes[0].coarse);
  CHECK(far_layer.meshes[1].coarse);
  CHECK_FALSE(near_layer.meshes[0].coarse);
  CHECK_FALSE(near_layer.meshes[1].coarse);
  // The same instances either way: only the unit mesh changes.
  CHECK(far_layer.meshes[0].instances.size() == near_layer.meshes[0].instances.size());
}

namespace {
/// Long semi-axis of a base ellipsoid instance in output pixels (its model matrix's first column).
float ellipsoid_px(const MeshInstance& inst, const View& view) {
  const glm::vec3 centre(inst.model[3]);
  return glm::length(glm::vec3(inst.model[0])) / view.world_per_pixel(view.depth_of(centre));
}

/// Instances of `batch` drawn with the fine unit mesh.
std::vector<bool> fine_instances(const MeshBatch& batch) {
  std::vector<bool> fine(batch.instances.size(), !batch.coarse);
  if (batch.coarse && batch.fine.size() == batch.instances.size())
    for (std::size_t i = 0; i < fine.size(); ++i) fine[i] = batch.fine[i] != 0;
  return fine;
}
}  // namespace

TEST_CASE("All-NT: the level of detail counts pixels at the preset's internal resolution", "[allnt]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  const AllNtStyle style;
  // From 35 units every ellipsoid is between 1 and 2 times coarse_below_px across in output pixels:
  // fine meshes at full resolution, coarse ones at the interactive preset's half resolution.
  const View view = view_at(scene, 35.0f);
  DrawLayer full, interactive;
  scene.quality = Quality::full;
  append_all_nt(scene, view, 1.0f, full);
  scene.quality = Quality::interactive;
  append_all_nt(scene, view, 1.0f, interactive);
  REQUIRE(full.meshes.size() == 2);
  REQUIRE(interactive.meshes.size() == 2);
  for (const MeshInstance& inst : full.meshes[0].instances) {
    CHECK(ellipsoid_px(inst, view) > style.coarse_below_px);
    CHECK(ellipsoid_px(inst, view) < 2.0f * style.coarse_below_px);
  }
  for (const MeshBatch& batch : full.meshes) CHECK_FALSE(batch.coarse);
  for (const MeshBatch& batch : interactive.meshes) {
    CHECK(batch.coarse);
    CHECK(batch.fine.empty());
  }
  CHECK(interactive.meshes[0].instances.size() == full.meshes[0].instances.size());
}

TEST_CASE("All-NT: near nucleotides get fine meshes and far ones coarse in one view", "[allnt]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  scene.quality = Quality::full;
  const AllNtStyle style;
  // Look along the duplex (its two farthest nucleotides) from where the ellipsoids at the near end are
  // wider than coarse_below_px and those at the far end narrower.
  glm::vec3 a = scene.positions[0], b = scene.positions[0];
  for (const glm::vec3& p : scene.positions)
    for (const glm::vec3& q : scene.positions)
      if (glm::distance(p, q) > glm::distance(a, b)) a = p, b = q;
  const glm::vec3 axis = glm::normalize(a - b);
  Camera c;
  c.target = 0.5f * (a + b);
  c.pitch = std::asin(axis.y);
  c.yaw = std::atan2(axis.x, axis.z);
  c.distance = 403.0f / style.coarse_below_px;  // 8 px at the target: 0.30 / (2 tan 15 deg / 720 px)
  const View view = make_view(c, 1280, 720, 30.0f);
  DrawLayer layer;
  append_all_nt(scene, view, 1.0f, layer);
  REQUIRE(layer.meshes.size() == 2);
  const MeshBatch& ellipsoids = layer.meshes[0];
  const std::vector<bool> fine = fine_instances(ellipsoids);
  float fine_far = 0.0f, coarse_near = 1e9f;
  std::size_t fines = 0;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    const float depth = view.depth_of(glm::vec3(ellipsoids.instances[i].model[3]));
    // The decision is taken at the backbone site, a fraction of a unit from the ellipsoid's centre.
    if (fine[i]) {
      CHECK(ellipsoid_px(ellipsoids.instances[i], view) > 0.95f * style.coarse_below_px);
      fine_far = std::max(fine_far, depth), ++fines;
    } else {
      CHECK(ellipsoid_px(ellipsoids.instances[i], view) < 1.05f * style.coarse_below_px);
      coarse_near = std::min(coarse_near, depth);
    }
  }
  CHECK(fines > 0);
  CHECK(fines < fine.size());
  CHECK(fine_far < coarse_near + 1.0f);
  // Each nucleotide's sticks follow its ellipsoid.
  const std::vector<bool> stick_fine = fine_instances(layer.meshes[1]);
  REQUIRE(layer.meshes[1].nucleotides.size() == stick_fine.size());
  std::vector<int> nt_fine(scene.size(), -1);
  for (std::size_t i = 0; i < fine.size(); ++i) nt_fine[std::size_t(ellipsoids.nucleotides[i])] = fine[i];
  for (std::size_t i = 0; i < stick_fine.size(); ++i)
    CHECK(nt_fine[std::size_t(layer.meshes[1].nucleotides[i])] == int(stick_fine[i]));
}

TEST_CASE("All-NT: tiny meshes only while every ellipsoid is under tiny_below_px", "[allnt]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  scene.quality = Quality::interactive;
  const AllNtStyle style;
  // From 2000 units every base is under a pixel; from 35 units (interactive: half resolution) between
  // 4 and 8 pixels: coarse, not tiny.
  DrawLayer far_layer, middle_layer, no_tiny;
  append_all_nt(scene, view_at(scene, 2000.0f), 1.0f, far_layer);
  append_all_nt(scene, view_at(scene, 35.0f), 1.0f, middle_layer);
  AllNtStyle without = style;
  without.tiny_below_px = 0.0f;
  append_all_nt(scene, view_at(scene, 2000.0f), 1.0f, no_tiny, without);
  REQUIRE(far_layer.meshes.size() == 2);
  REQUIRE(middle_layer.meshes.size() == 2);
  for (std::size_t b = 0; b < 2; ++b) {
    INFO("batch " << b);
    CHECK(far_layer.meshes[b].coarse);
    CHECK(far_layer.meshes[b].tiny);
    CHECK(middle_layer.meshes[b].coarse);
    CHECK_FALSE(middle_layer.meshes[b].tiny);
    CHECK_FALSE(no_tiny.meshes[b].tiny);
    // Only the unit mesh changes.
    CHECK(far_layer.meshes[b].instances.size() == no_tiny.meshes[b].instances.size());
  }
  // Just above the limit, a single nucleotide that is not tiny keeps the whole batch coarse.
  const View view = view_at(scene, 35.0f);
  float smallest = 1e9f;
  for (const MeshInstance& inst : middle_layer.meshes[0].instances)
    smallest = std::min(smallest, ellipsoid_px(inst, view) * 0.5f);  // internal pixels (half resolution)
  CHECK(smallest > style.tiny_below_px);
}
