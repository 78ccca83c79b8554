// GL tests of levels 5-7 and the six transitions (issue 5, issue 6), rendered with llvmpipe through
// headless EGL: L = k matches level k, no jump cuts from k to k+1, snakes cut at periodic crossings
// only with --pbc box. A failing test writes its images next to the test output.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <queue>

#include "level5_precise_snakes.hpp"
#include "level5_scene_fixture.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset;
using namespace synopset::renderer;

namespace {

Renderer& gl() {
  static std::unique_ptr<Renderer> r = Renderer::create();
  return *r;
}

// Mean absolute difference per channel, 0..255.
double image_diff(const Image& a, const Image& b) {
  REQUIRE(a.rgba.size() == b.rgba.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) sum += std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
  return sum / (3.0 * double(a.rgba.size() / 4));
}

// The image averaged over blocks of `block` x `block` pixels: what the picture shows at a glance. A
// jump cut changes it; a thin tube sliding by a few pixels (smooth motion) barely does.
Image block_average(const Image& img, int block) {
  Image out;
  out.width = img.width / block;
  out.height = img.height / block;
  out.rgba.assign(std::size_t(out.width) * out.height * 4, 255);
  for (int by = 0; by < out.height; ++by)
    for (int bx = 0; bx < out.width; ++bx)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int y = 0; y < block; ++y)
          for (int x = 0; x < block; ++x) sum += img.pixel(bx * block + x, by * block + y)[c];
        out.rgba[(std::size_t(by) * out.width + bx) * 4 + c] = std::uint8_t(sum / (block * block));
      }
  return out;
}

// Renders at level L with the camera a caller with the automatic camera on would set.
Image render_at(Scene scene, float level) {
  scene.level = level;
  scene.camera = camera_for_level(scene, level, scene.camera);
  Image img;
  gl().render(scene, img);
  return img;
}

// Snodin's plane as the scene builders make it (issue 18), at interactive quality.
Scene plane_scene() {
  Scene s = renderer::test::snodin_world_scene(320, 180);
  s.quality = Quality::interactive;
  return s;
}

// Foreground blobs (pixels differing from the background) larger than min_pixels, 4-connected.
int blobs(const Image& img, glm::vec3 background, int min_pixels) {
  const int w = img.width, h = img.height;
  std::vector<char> fg(std::size_t(w) * h, 0), seen(fg.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto* p = img.pixel(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(p[c]) - int(background[c] * 255.0f + 0.5f));
      fg[std::size_t(y) * w + x] = d > 30;
    }
  int count = 0;
  for (std::size_t i = 0; i < fg.size(); ++i) {
    if (!fg[i] || seen[i]) continue;
    int size = 0;
    std::queue<std::size_t> q;
    q.push(i);
    seen[i] = 1;
    while (!q.empty()) {
      const std::size_t j = q.front();
      q.pop();
      ++size;
      const int x = int(j % w), y = int(j / w);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
        const std::size_t n = std::size_t(ny[k]) * w + nx[k];
        if (fg[n] && !seen[n]) seen[n] = 1, q.push(n);
      }
    }
    if (size >= min_pixels) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("L = k renders level k, and each transition starts and ends on its levels", "[gl][transition]") {
  const Scene scene = plane_scene();
  for (int k = 1; k <= 6; ++k) {
    const Image level_k = render_at(scene, float(k));
    const Image level_k1 = render_at(scene, float(k + 1));
    const Image start = render_at(scene, float(k) + 1e-3f);
    const Image end = render_at(scene, float(k + 1) - 1e-3f);
    const double endpoints = image_diff(level_k, level_k1);
    const double d_start = image_diff(level_k, start), d_end = image_diff(level_k1, end);
    INFO("transition " << k << "->" << k + 1 << ": endpoints differ by " << endpoints << ", start by "
                       << d_start << ", end by " << d_end);
    CHECK(endpoints > 2.0);  // the levels really look different
    // The transition's first and last images are the levels' own within a tenth of what separates the
    // two levels (the split progress bar samples its spheres per strand, so silhouettes move by a pixel).
    const bool ok = d_start < 0.1 * endpoints && d_end < 0.1 * endpoints;
    CHECK(ok);
    if (!ok) {
      renderer::test::save_image(start, "transition_start_" + std::to_string(k));
      renderer::test::save_image(level_k, "transition_level_" + std::to_string(k));
      renderer::test::save_image(end, "transition_end_" + std::to_string(k));
    }
  }
}

TEST_CASE("stepping from k to k+1 by 0.05 has no jump cut", "[gl][transition]") {
  const Scene scene = plane_scene();
  const int block = 10;  // 320 x 180 -> 32 x 18
  for (int k = 1; k <= 6; ++k) {
    const Image a = render_at(scene, float(k));
    const Image b = render_at(scene, float(k + 1));
    const double endpoints = image_diff(block_average(a, block), block_average(b, block));
    Image prev = a;
    double worst = 0.0;
    int worst_step = 0;
    std::string steps;
    for (int i = 1; i <= 20; ++i) {
      const Image cur = render_at(scene, float(k) + 0.05f * float(i));
      const double d = image_diff(block_average(prev, block), block_average(cur, block));
      if (d > worst) worst = d, worst_step = i;
      steps += " " + std::to_string(d).substr(0, 5);
      if (d > 0.5 * endpoints) {
        renderer::test::save_image(prev, "jump_" + std::to_string(k) + "_" + std::to_string(i - 1));
        renderer::test::save_image(cur, "jump_" + std::to_string(k) + "_" + std::to_string(i));
      }
      prev = cur;
    }
    INFO("transition " << k << "->" << k + 1 << ": endpoints " << endpoints << ", worst step " << worst
                       << " at " << worst_step << "; steps:" << steps);
    CHECK(worst <= 0.5 * endpoints);
  }
}

TEST_CASE("with --pbc box a snake breaks where a strand crosses the box, with --pbc center it does not",
          "[gl][snakes]") {
  synopset::test::Dataset ds("oxdna-runs/duplex20-pbc", "new_generated.top", "trajectory.dat");
  // A frame where, wrapped into the box, a strand is cut by a box face.
  std::size_t frame = 0;
  Scene box;
  for (; frame < ds.store->frame_count(); frame += 10) {
    box = synopset::test::scene_of(ds, frame, analysis::PbcMode::box);
    if (snake_pieces(box, snake_chains(box)).size() > box.strands.size()) break;
  }
  REQUIRE(frame < ds.store->frame_count());
  Scene centre = synopset::test::scene_of(ds, frame, analysis::PbcMode::center);
  for (Scene* s : {&box, &centre}) {
    s->width = 480;
    s->height = 270;
    s->level = 5.0f;
    s->status.assign(s->size(), Status::correct);
    s->camera.yaw = 0.3f;
    s->camera.pitch = 0.2f;
    // Frame the whole periodic box, the same in both modes' images.
    s->camera = fit_camera_sphere(s->camera, glm::vec3(7.5f), 7.5f * 1.8f, 480.0f / 270.0f);
  }
  // Centre mode sits around the periodic centre: frame it around its own mean instead.
  centre.camera = fit_camera(centre.camera, centre.positions, 480.0f / 270.0f);
  Image img_box, img_centre;
  gl().render(box, img_box);
  gl().render(centre, img_centre);
  const int n_box = blobs(img_box, box.background, 40), n_centre = blobs(img_centre, centre.background, 40);
  INFO("frame " << frame << ": " << n_box << " pieces with --pbc box, " << n_centre << " with --pbc center");
  CHECK(n_box >= 2);
  CHECK(n_centre == 1);
  if (n_box < 2 || n_centre != 1) {
    renderer::test::save_image(img_box, "snakes_pbc_box");
    renderer::test::save_image(img_centre, "snakes_pbc_center");
  }
  CHECK(gl().gl_error_count() == 0);
}
