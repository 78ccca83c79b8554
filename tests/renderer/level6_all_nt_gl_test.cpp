// GL test of All-NT (issue 5): base type colours appear only near the camera; sticks keep the status.
#include <catch2/catch.hpp>

#include <memory>

#include "level5_scene_fixture.hpp"
#include "level6_all_nt.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset;
using namespace synopset::renderer;

namespace {

// Pixels clearly of the base colours (colours.hpp): G (magenta-red), T (amber), A and C (blues); with
// every status `correct` (green) and grey strands nothing else in the image has those hues.
int base_coloured_pixels(const Image& img) {
  int n = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
    const bool red = r > g + 70 && r > b + 70;
    const bool yellow = r > 120 && g > 100 && b < r - 80 && b < g - 60;
    const bool blue = b > r + 60 && b > g + 15;
    n += red || yellow || blue;
  }
  return n;
}

}  // namespace

TEST_CASE("All-NT shows base type colours only near the camera", "[gl][allnt]") {
  synopset::test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  Scene scene = synopset::test::scene_of(ds, 0, analysis::PbcMode::center);
  scene.width = 400;
  scene.height = 300;
  scene.level = 6.0f;
  scene.status.assign(scene.size(), Status::correct);
  for (auto& s : scene.strands) s.colour = glm::vec3(0.5f);
  scene.camera.yaw = 0.4f;
  scene.camera.pitch = 0.2f;
  const Camera fitted = fit_camera(scene.camera, scene.positions, 4.0f / 3.0f);
  auto gl = Renderer::create();
  const float near_distance = AllNtStyle{}.base_colour_distance;

  Scene far = scene;
  far.camera = fitted;
  far.camera.distance = std::max(fitted.distance, 3.0f * near_distance);
  Scene near = scene;
  near.camera = fitted;
  near.camera.distance = 0.5f * near_distance;
  Image img_far, img_near;
  gl->render(far, img_far);
  gl->render(near, img_near);
  const int n_far = base_coloured_pixels(img_far), n_near = base_coloured_pixels(img_near);
  INFO("base-coloured pixels: far " << n_far << ", near " << n_near);
  CHECK(n_far == 0);
  CHECK(n_near > 500);
  if (n_far != 0 || n_near <= 500) {
    renderer::test::save_image(img_far, "allnt_far");
    renderer::test::save_image(img_near, "allnt_near");
  }
  CHECK(gl->gl_error_count() == 0);
}
