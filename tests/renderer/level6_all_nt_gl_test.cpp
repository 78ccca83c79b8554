// GL test of All-NT (issue 5): base type colours appear only near the camera; sticks keep the status.
#include <catch2/catch.hpp>

#include <array>
#include <cstdlib>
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

TEST_CASE("All-NT seen whole with tiny meshes shows the picture the coarse meshes show", "[gl][allnt]") {
  // 10^5 nucleotides seen whole are a pixel or two each: the tiny unit meshes (half the triangles) must
  // cover the same pixels in the same status colours.
  synopset::test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  Scene scene = synopset::test::scene_of(ds, 0, analysis::PbcMode::center);
  scene.quality = Quality::interactive;
  scene.status.assign(scene.size(), Status::correct);
  for (std::size_t i = 0; i < scene.size(); i += 3) scene.status[i] = Status::incorrect;
  for (auto& s : scene.strands) s.colour = glm::vec3(0.5f);
  // The nearest camera at which every base is tiny (under 3 internal pixels): the largest tiny bases.
  const Camera fitted = fit_camera(scene.camera, scene.positions, 16.0f / 9.0f);
  View view;
  for (float k = 1.0f; k < 50.0f; k *= 1.1f) {
    Camera c = fitted;
    c.distance *= k;
    view = make_view(c, 1280, 720, 30.0f);
    DrawLayer probe;
    append_all_nt(scene, view, 1.0f, probe);
    if (probe.meshes[0].tiny) break;
  }
  auto gl = Renderer::create();
  auto render = [&](const AllNtStyle& style, bool& tiny) {
    DrawList list;
    list.view = view;
    list.layers.emplace_back();
    append_all_nt(scene, view, 1.0f, list.layers.back(), style);
    tiny = list.layers.back().meshes[0].tiny;
    Image img;
    gl->render_draw_list(list, Quality::interactive, img);
    return img;
  };
  AllNtStyle coarse_only;
  coarse_only.tiny_below_px = 0.0f;
  bool tiny_a = false, tiny_b = true;
  const Image a = render(AllNtStyle{}, tiny_a), b = render(coarse_only, tiny_b);
  REQUIRE(tiny_a);
  REQUIRE_FALSE(tiny_b);
  // Pixels not the white background, and pixels of each status colour (green and red dominate).
  auto counts = [](const Image& img) {
    std::array<int, 3> n{0, 0, 0};  // drawn, green, red
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
      const int r = img.rgba[i], g = img.rgba[i + 1], bl = img.rgba[i + 2];
      if (r + g + bl < 3 * 245) ++n[0];
      if (g > r + 40 && g > bl + 40) ++n[1];
      if (r > g + 60 && r > bl + 60) ++n[2];
    }
    return n;
  };
  const auto ca = counts(a), cb = counts(b);
  INFO("tiny: drawn " << ca[0] << ", green " << ca[1] << ", red " << ca[2] << "; coarse: drawn " << cb[0]
                      << ", green " << cb[1] << ", red " << cb[2]);
  REQUIRE(cb[0] > 200);
  CHECK(std::abs(ca[0] - cb[0]) <= cb[0] / 10);
  REQUIRE(cb[1] > 50);
  REQUIRE(cb[2] > 20);
  CHECK(std::abs(ca[1] - cb[1]) <= cb[1] / 5);
  CHECK(std::abs(ca[2] - cb[2]) <= cb[2] / 5);
  if (std::abs(ca[0] - cb[0]) > cb[0] / 10) {
    renderer::test::save_image(a, "allnt_tiny");
    renderer::test::save_image(b, "allnt_coarse_only");
  }
  CHECK(gl->gl_error_count() == 0);
}
