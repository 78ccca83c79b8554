// GL tests (label `gl`): render with llvmpipe through headless EGL and check what a person would see.
// A failing check writes the rendered image next to the test output (the working directory).
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <memory>

#include "representation.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

Renderer& shared_renderer() {
  static std::unique_ptr<Renderer> r = [] {
    RendererOptions o;
    o.debug = true;
    return Renderer::create(o);
  }();
  return *r;
}

glm::vec3 rgb_at(const Image& img, int x, int y) {
  const auto* p = img.pixel(x, y);
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

bool is_background(const Image& img, int x, int y) {
  const auto* p = img.pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

/// Nearest status colour by chromaticity (colour / its largest channel), so shading does not matter.
int nearest_status(glm::vec3 c) {
  const std::array<Status, 4> kinds{Status::correct, Status::single, Status::unbonded, Status::incorrect};
  auto chroma = [](glm::vec3 v) { return v / std::max({v.r, v.g, v.b, 1e-3f}); };
  int best = -1;
  float best_d = 1e9f;
  for (int i = 0; i < 4; ++i) {
    const float d = glm::length(chroma(c) - chroma(status_colour(kinds[i], Palette::standard)));
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

int kind_of(Status s) {
  switch (s) {
    case Status::correct:
      return 0;
    case Status::single:
      return 1;
    case Status::unbonded:
      return 2;
    default:
      return 3;
  }
}

/// Adds the small scene's 2D layout: an L-shaped strand and two more, well apart.
void add_small_layout(Scene& scene) {
  scene.layout2d.strands = {{{{0, {-0.8f, 0.5f, 0}}, {5, {0.0f, 0.5f, 0}}, {11, {0.0f, -0.5f, 0}}}},
                            {{{0, {0.4f, 0.6f, 0}}, {7, {0.9f, 0.6f, 0}}}},
                            {{{0, {0.3f, -0.2f, 0}}, {9, {0.9f, -0.2f, 0}}, {19, {0.9f, -0.9f, 0}}}}};
}

/// Pixels from (x, y) in direction (dx, dy) until the background (capped at `limit`).
int run_length(const Image& img, int x, int y, int dx, int dy, int limit) {
  int n = 0;
  while (n < limit) {
    const int qx = x + dx * (n + 1), qy = y + dy * (n + 1);
    if (qx < 0 || qy < 0 || qx >= img.width || qy >= img.height || is_background(img, qx, qy)) break;
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("the renderer starts headless and reports what it runs on", "[gl]") {
  Renderer& r = shared_renderer();
  CHECK(r.description().find("EGL platform:") == 0);
  CHECK(r.description().find("4.5") != std::string::npos);
}

TEST_CASE("Progress Bar: colour widths equal the status fractions within 1 px", "[gl]") {
  Scene scene = test::small_scene(800, 200);
  scene.level = 1.0f;
  const Image img = shared_renderer().render(scene);
  const int y = 100;
  std::array<int, 4> count{};
  int first = -1, last = -1, prev_kind = -1;
  bool ordered = true;
  for (int x = 0; x < img.width; ++x) {
    if (is_background(img, x, y)) continue;
    if (first < 0) first = x;
    last = x;
    const int k = nearest_status(rgb_at(img, x, y));
    ++count[k];
    ordered &= k >= prev_kind;
    prev_kind = k;
  }
  const int total = last - first + 1;
  const float bar = 0.84f * 800.0f;
  const std::array<float, 4> fraction{0.4f, 0.1f, 0.3f, 0.2f};  // correct, single, unbonded, incorrect
  bool ok = ordered && std::abs(float(total) - bar) <= 1.0f;
  for (int k = 0; k < 4; ++k) ok &= std::abs(float(count[k]) - fraction[k] * bar) <= 1.0f;
  if (!ok) test::save_image(img, "progress_bar_widths_failed");
  INFO("total " << total << " green " << count[0] << " light " << count[1] << " grey " << count[2] << " red "
                << count[3]);
  CHECK(ordered);
  CHECK(ok);
  // Flat shading: the colour is the same at the top and the middle of the bar.
  CHECK(rgb_at(img, first + 20, y) == rgb_at(img, first + 20, y + 4));
}

TEST_CASE("Heatbar Array: contour stripes match the statuses nucleotide by nucleotide", "[gl]") {
  Scene scene = test::small_scene(800, 400);
  scene.level = 2.0f;
  scene.strand_order = {1, 2, 0};
  const Image img = shared_renderer().render(scene);
  const View view = scene_view(scene);
  const auto chains = heatbar_chains(scene, view);
  const DrawList list = build_draw_list(scene);
  const float band_fraction = list.layers[0].halo_band;
  int mismatches = 0, inside_wrong = 0, checked = 0;
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const float r_px = chains[s].radius / view.world_per_pixel(view.depth_of(chains[s].points[0]));
    for (std::size_t k = 0; k < chains[s].points.size(); ++k) {
      const glm::vec2 c = view.project(chains[s].points[k]);
      // Lower contour band (away from the highlight), and the bar's middle (identity colour).
      const int band =
          nearest_status(rgb_at(img, int(c.x), int(std::lround(c.y - r_px + 0.5f * band_fraction * r_px))));
      const Status want = scene.status[std::size_t(scene.strands[s].nucleotides[k])];
      mismatches += band != kind_of(want);
      const glm::vec3 mid = rgb_at(img, int(c.x), int(c.y)), id = scene.strands[s].colour;
      inside_wrong +=
          glm::length(mid / std::max({mid.r, mid.g, mid.b}) - id / std::max({id.r, id.g, id.b})) > 0.25f;
      ++checked;
    }
  }
  if (mismatches + inside_wrong > 0) test::save_image(img, "heatbar_stripes_failed");
  CHECK(checked == 40);
  CHECK(mismatches == 0);
  CHECK(inside_wrong == 0);
}

TEST_CASE("Schematic-2D: each layout point is drawn within 1 px of where the layout puts it", "[gl]") {
  Scene scene = test::small_scene(800, 600);
  add_small_layout(scene);
  scene.level = 3.0f;
  const Image img = shared_renderer().render(scene);
  const View view = scene_view(scene);
  const auto chains = schematic2d_chains(scene, view);
  const Fit2d fit = fit_layout2d(scene.layout2d, 800, 600);
  int bad = 0, checked = 0;
  for (std::size_t s = 0; s < 3; ++s) {
    const float r_px = chains[s].radius / view.world_per_pixel(view.depth_of(chains[s].points[0]));
    const int limit = int(4.0f * r_px) + 4;
    for (const auto& p : scene.layout2d.strands[s].points) {
      const glm::vec2 px = fit.to_pixels(glm::vec2(p.p));
      const int x = int(std::floor(px.x)), y = int(std::floor(px.y));
      bool ok = !is_background(img, x, y);
      // Along each axis: a short run both ways means a bar across it (centred within 1 px); a short run
      // one way only means a cap or a corner: that side is one radius away.
      const std::array<std::array<int, 2>, 2> runs{
          {{run_length(img, x, y, 1, 0, limit), run_length(img, x, y, -1, 0, limit)},
           {run_length(img, x, y, 0, 1, limit), run_length(img, x, y, 0, -1, limit)}}};
      for (const auto& axis : runs) {
        const bool a = axis[0] < limit, b = axis[1] < limit;
        if (a && b)
          ok &= std::abs(axis[0] - axis[1]) <= 2;
        else if (a)
          ok &= std::abs(float(axis[0]) + 0.5f - r_px) <= 1.5f;
        else if (b)
          ok &= std::abs(float(axis[1]) + 0.5f - r_px) <= 1.5f;
      }
      if (!ok)
        UNSCOPED_INFO("strand " << s << " point k=" << p.k << " at " << px.x << "," << px.y << " runs "
                                << runs[0][0] << " " << runs[0][1] << " " << runs[1][0] << " " << runs[1][1]
                                << " r_px " << r_px);
      bad += !ok;
      ++checked;
    }
  }
  if (bad > 0) test::save_image(img, "schematic2d_points_failed");
  CHECK(checked == 8);
  CHECK(bad == 0);
}

TEST_CASE("repeated renders are identical, also after other scenes and sizes", "[gl]") {
  Renderer& r = shared_renderer();
  Scene scene = test::snodin_scene(640, 360);
  for (float level : {1.0f, 2.0f, 3.0f, 4.0f}) {
    scene.level = level;
    scene.camera = front_camera(scene.structure_radius, 640, 360);
    scene.camera.yaw = 0.4f;
    const Image a = r.render(scene);
    Scene other = test::small_scene(300, 200);
    other.level = 2.0f;
    r.render(other);
    const Image b = r.render(scene);
    if (a.rgba != b.rgba) test::save_image(b, "repeat_level" + std::to_string(int(level)) + "_failed");
    CHECK(a.rgba == b.rgba);
  }
  scene.quality = Quality::interactive;
  const Image a = r.render(scene), b = r.render(scene);
  CHECK(a.width == 640);
  CHECK(a.rgba == b.rgba);
}

TEST_CASE("no GL errors, and every GL object is released", "[gl]") {
  Renderer& shared = shared_renderer();
  Scene scene = test::snodin_scene(320, 240);
  const int before_errors = shared.gl_error_count();
  {
    auto r = Renderer::create();
    const int after_create = r->live_gl_objects();
    for (float level : {1.0f, 2.0f, 3.0f, 4.0f}) {
      scene.level = level;
      r->render(scene);
    }
    const int after_frames = r->live_gl_objects();
    for (int i = 0; i < 3; ++i) {
      scene.width = 320 + 16 * i;  // resizing replaces the targets, never piles them up
      r->render(scene);
    }
    CHECK(r->live_gl_objects() == after_frames);
    CHECK(after_frames > after_create);
  }
  // Frames of the same size allocate nothing new.
  shared.render(scene);
  const int shared_objects = shared.live_gl_objects();
  shared.render(scene);
  CHECK(shared.live_gl_objects() == shared_objects);
  {
    auto r = Renderer::create();
    r->render(scene);
  }
  const int baseline = shared.live_gl_objects();
  {
    auto r = Renderer::create();
    r->render(scene);
    CHECK(r->live_gl_objects() > baseline);
  }
  CHECK(shared.live_gl_objects() == baseline);
  CHECK(shared.gl_error_count() == before_errors);
  CHECK(shared.gl_error_count() == 0);
}

TEST_CASE("a forced platform that does not exist gives a clear start-up error", "[gl]") {
  setenv("SYNOPSET_EGL_PLATFORM", "warp-drive", 1);
  CHECK_THROWS_WITH(Renderer::create(),
                    Catch::Contains("SYNOPSET_EGL_PLATFORM must be auto, device or surfaceless"));
  setenv("SYNOPSET_EGL_PLATFORM", "surfaceless", 1);
  auto r = Renderer::create();
  CHECK(r->description().find("surfaceless") != std::string::npos);
  unsetenv("SYNOPSET_EGL_PLATFORM");
}
