// GL tests (label `gl`) of what a person sees (issue 19): anti-aliased edges, the identity colour of
// thin tubes, small counts on the Progress Bar, contrast mid-cross-fade, the 1 -> 2 colour blend.
// A failing check writes the rendered image next to the test output.
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

Renderer& gl() {
  static std::unique_ptr<Renderer> r = Renderer::create();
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

bool near_background(const Image& img, int x, int y) {
  const auto* p = img.pixel(x, y);
  return p[0] >= 250 && p[1] >= 250 && p[2] >= 250;
}

Image render_at(Scene scene, float level, float zoom = 1.0f) {
  scene.level = level;
  scene.camera = camera_for_level(scene, level, scene.camera);
  scene.camera.distance /= zoom;
  Image img;
  gl().render(scene, img);
  return img;
}

// Chromaticity (colour over its largest channel): shading and anti-aliasing towards white change it
// little.
glm::vec3 chroma(glm::vec3 c) {
  return c / std::max({c.r, c.g, c.b, 1e-3f});
}

// Mean CIEDE2000 of the foreground pixels from the background.
double mean_contrast(const Image& img) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (!is_background(img, x, y)) sum += delta_e(rgb_at(img, x, y), glm::vec3(1.0f)), ++n;
  return n ? sum / n : 0.0;
}

}  // namespace

TEST_CASE("anti-aliasing: silhouettes have intermediate colours at levels 4-6 and both presets",
          "[gl][look]") {
  for (Quality q : {Quality::full, Quality::interactive})
    for (float level : {4.0f, 5.0f, 6.0f}) {
      Scene scene = test::snodin_world_scene(320, 180);
      scene.quality = q;
      const Image img = render_at(scene, level);
      // Silhouette pixels: foreground with a background neighbour. Blended ones are lighter than the
      // pixel two steps further in (towards the object): partly covered, as an edge drawn with
      // anti-aliasing is; without it each is the object's full colour.
      int silhouette = 0, blended = 0;
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int y = 3; y < img.height - 3; ++y)
        for (int x = 3; x < img.width - 3; ++x) {
          if (near_background(img, x, y)) continue;
          for (int k = 0; k < 4; ++k) {
            if (!near_background(img, x + dx[k], y + dy[k])) continue;
            const int ix = x - 2 * dx[k], iy = y - 2 * dy[k];
            if (near_background(img, ix, iy)) break;
            ++silhouette;
            const float here = glm::length(glm::vec3(1.0f) - rgb_at(img, x, y));
            const float inside = glm::length(glm::vec3(1.0f) - rgb_at(img, ix, iy));
            blended += here < 0.8f * inside;
            break;
          }
        }
      const double share = silhouette ? double(blended) / silhouette : 0.0;
      INFO("level " << level << (q == Quality::full ? " full" : " interactive") << ": " << blended << " of "
                    << silhouette << " silhouette pixels blended (" << share << ")");
      CHECK(silhouette > 100);
      CHECK(share >= 0.3);
      if (share < 0.3) test::save_image(img, "aa_level" + std::to_string(int(level)) + "_failed");
    }
}

TEST_CASE("a thin tube keeps its identity colour on at least 40 % of its width", "[gl][look]") {
  // Precise Snakes small on screen (the structure zoomed out): tubes a few pixels wide.
  for (float zoom : {0.35f, 1.0f}) {
    Scene scene = test::snodin_world_scene(320, 180);
    const Image img = render_at(scene, 5.0f, zoom);
    std::vector<glm::vec3> ids;
    for (const auto& s : scene.strands) ids.push_back(chroma(s.colour));
    std::vector<glm::vec3> statuses;
    for (Status s : {Status::correct, Status::single, Status::unbonded, Status::incorrect})
      statuses.push_back(chroma(status_colour(s, scene.palette)));
    int identity = 0, status = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        if (is_background(img, x, y)) continue;
        const glm::vec3 c = chroma(rgb_at(img, x, y));
        float best_id = 1e9f, best_status = 1e9f;
        for (const auto& v : ids) best_id = std::min(best_id, glm::length(c - v));
        for (const auto& v : statuses) best_status = std::min(best_status, glm::length(c - v));
        (best_id < best_status ? identity : status) += 1;
      }
    const double share = double(identity) / std::max(identity + status, 1);
    INFO("zoom " << zoom << ": identity " << identity << " status " << status << " share " << share);
    CHECK(identity + status > 200);
    CHECK(share >= 0.4);
    if (share < 0.4) test::save_image(img, "thin_tube_identity_failed");
  }
}

TEST_CASE("Progress Bar: 2 misbonded of 768 show as at least 2 full-height red columns", "[gl][look]") {
  for (const glm::ivec2 size : {glm::ivec2(320, 180), glm::ivec2(1280, 720)}) {
    Scene scene;
    scene.width = size.x;
    scene.height = size.y;
    scene.level = 1.0f;
    SceneStrand strand;
    for (int i = 0; i < 768; ++i) strand.nucleotides.push_back(i);
    strand.colour = strand_colour(0);
    scene.strands.push_back(strand);
    scene.positions.assign(768, glm::vec3(0.0f));
    for (int i = 0; i < 768; ++i) scene.positions[std::size_t(i)].x = 0.3f * float(i);
    scene.structure_radius = 120.0f;
    scene.status.assign(768, Status::correct);
    scene.status[400] = scene.status[401] = Status::incorrect;
    const Image img = gl().render(scene);
    const glm::vec3 red = status_colour(Status::incorrect, scene.palette);
    const glm::vec3 green = status_colour(Status::correct, scene.palette);
    auto is_red = [&](int x, int y) {
      const glm::vec3 c = rgb_at(img, x, y);
      return glm::length(c - red) < glm::length(c - green) && glm::length(c - red) < 0.2f;
    };
    const int mid = size.y / 2;
    int first = -1, last = -1;
    for (int x = 0; x < size.x; ++x)
      if (!is_background(img, x, mid)) last = x, first = first < 0 ? x : first;
    REQUIRE(first >= 0);
    // The bar's height in its middle.
    int height = 0;
    for (int y = 0; y < size.y; ++y) height += !is_background(img, (first + last) / 2, y);
    int red_columns = 0, short_columns = 0;
    for (int x = first; x <= last; ++x) {
      if (!is_red(x, mid)) continue;
      ++red_columns;
      int h = 0;
      for (int y = 0; y < size.y; ++y) h += is_red(x, y);
      short_columns += h < height - 1;
    }
    INFO(size.x << "x" << size.y << ": bar " << first << ".." << last << " height " << height << ", "
                << red_columns << " red columns, " << short_columns << " of them shorter than the bar");
    CHECK(red_columns >= 2);
    CHECK(red_columns <= 4);
    CHECK(short_columns == 0);
    if (red_columns < 2 || short_columns > 0) test::save_image(img, "progress_bar_small_count_failed");
  }
}

TEST_CASE("cross-fades keep their contrast against the background mid-way", "[gl][look]") {
  const Scene scene = test::snodin_world_scene(320, 180);
  for (int k : {5, 6}) {
    const double a = mean_contrast(render_at(scene, float(k)));
    const double b = mean_contrast(render_at(scene, float(k + 1)));
    const Image mid_img = render_at(scene, float(k) + 0.5f);
    const double mid = mean_contrast(mid_img);
    INFO(k << " -> " << k + 1 << ": mean CIEDE2000 from the background " << a << ", mid-way " << mid << ", "
           << b);
    CHECK(mid >= 0.9 * std::min(a, b));
    if (mid < 0.9 * std::min(a, b)) test::save_image(mid_img, "crossfade_" + std::to_string(k) + "_failed");
  }
}

TEST_CASE("1 -> 2: mid-way colours are no muddier than both ends (OKLab chroma)", "[gl][look]") {
  // Every nucleotide correct (green) on orange strands: the blend runs from the bar's green to each
  // strand's orange identity inside; in RGB its middle is an olive.
  Scene scene = test::small_scene(640, 360);
  scene.status.assign(scene.size(), Status::correct);
  for (auto& s : scene.strands) s.colour = from_rgb24(0xe07020);
  auto mean_chroma = [&](float level) {
    scene.level = level;
    const Image img = gl().render(scene);
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        if (is_background(img, x, y)) continue;
        // Inner pixels only (not the edges, which anti-aliasing blends with the white background).
        bool inner = true;
        for (int d = -2; d <= 2 && inner; ++d)
          inner = !is_background(img, x + d, y) && !is_background(img, x, y + d);
        if (!inner) continue;
        sum += oklab_chroma(rgb_at(img, x, y));
        ++n;
      }
    return n ? sum / n : 0.0;
  };
  const double c1 = mean_chroma(1.0f), c2 = mean_chroma(2.0f), mid = mean_chroma(1.5f);
  INFO("mean OKLab chroma: level 1 " << c1 << ", 1.5 " << mid << ", level 2 " << c2);
  CHECK(mid >= 0.9 * std::min(c1, c2));
}
