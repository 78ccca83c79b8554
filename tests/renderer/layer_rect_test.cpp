// layer_rect (pure): the rectangle post-processing is limited to holds every pixel a layer's spheres
// and meshes can cover.
#include <catch2/catch.hpp>

#include <cmath>

#include "layer_rect.hpp"
#include "level6_all_nt.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

/// Every sampled surface point of the layer in front of the camera projects inside `r`.
int points_outside(const DrawLayer& layer, const View& view, glm::ivec4 r) {
  int outside = 0, inside = 0;
  auto check = [&](glm::vec3 p) {
    if (view.depth_of(p) <= view.near_plane) return;
    const glm::vec2 q = view.project(p);
    const bool in = q.x >= float(r.x) && q.x <= float(r.z) && q.y >= float(r.y) && q.y <= float(r.w);
    (in ? inside : outside) += 1;
  };
  const float pi = 3.14159265f;
  auto unit_sphere = [&](auto&& f) {
    for (int i = 0; i <= 12; ++i)
      for (int j = 0; j < 24; ++j) {
        const float th = pi * float(i) / 12.0f, ph = 2.0f * pi * float(j) / 24.0f;
        f(glm::vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
      }
  };
  for (const SphereInstance& s : layer.spheres)
    unit_sphere([&](glm::vec3 u) { check(glm::vec3(s.centre_radius) + s.centre_radius.w * u); });
  for (const MeshBatch& batch : layer.meshes)
    for (const MeshInstance& m : batch.instances) {
      if (batch.kind == MeshKind::sphere) {
        unit_sphere([&](glm::vec3 u) { check(glm::vec3(m.model * glm::vec4(u, 1.0f))); });
      } else {
        for (int j = 0; j < 24; ++j)
          for (float z : {0.0f, 1.0f}) {
            const float ph = 2.0f * pi * float(j) / 24.0f;
            check(glm::vec3(m.model * glm::vec4(std::cos(ph), std::sin(ph), z, 1.0f)));
          }
      }
    }
  CHECK(inside > 0);
  return outside;
}

}  // namespace

TEST_CASE("layer_rect holds every sphere and mesh of an All-NT layer and no more than it needs",
          "[layer_rect]") {
  Scene scene = test::snodin_scene(1280, 720);
  scene.camera.yaw = 0.5f;
  scene.camera.pitch = 0.35f;
  const Camera c = camera_for_level(scene, 6.0f, scene.camera);
  const View view = make_view(c, 1280, 720, scene.structure_radius);
  DrawLayer layer;
  append_all_nt(scene, view, 1.0f, layer);
  REQUIRE(layer.meshes.size() == 2);
  const glm::ivec4 r = layer_rect(layer, view, 0.0f);
  CHECK(points_outside(layer, view, r) == 0);
  // The plane seen at an angle leaves much of the image empty: the rectangle is not the whole image.
  const float area = float(r.z - r.x) * float(r.w - r.y);
  CHECK(area < 0.6f * 1280.0f * 720.0f);
  CHECK(area > 0.05f * 1280.0f * 720.0f);

  // Meshes alone (no backbone spheres) are bounded as well.
  DrawLayer meshes_only = layer;
  meshes_only.spheres.clear();
  const glm::ivec4 m = layer_rect(meshes_only, view, 0.0f);
  CHECK(points_outside(meshes_only, view, m) == 0);
  CHECK(float(m.z - m.x) * float(m.w - m.y) < 0.6f * 1280.0f * 720.0f);
}

TEST_CASE("layer_rect: empty layers cover nothing and one at the near plane covers the image",
          "[layer_rect]") {
  Scene scene = test::snodin_scene(1280, 720);
  const View view = make_view(scene.camera, 1280, 720, scene.structure_radius);
  const glm::ivec4 none = layer_rect(DrawLayer{}, view, 2.0f);
  CHECK(none.z <= none.x);
  DrawLayer near;
  MeshBatch batch;
  MeshInstance inst;
  inst.model[3] = glm::vec4(view.eye, 1.0f);  // around the eye
  batch.instances.push_back(inst);
  near.meshes.push_back(batch);
  CHECK(layer_rect(near, view, 0.0f) == glm::ivec4(0, 0, 1280, 720));
}
