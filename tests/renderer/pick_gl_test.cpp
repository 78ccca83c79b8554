// Picking (issue 22) against what the GPU draws: render a known scene, project known sites of its
// nucleotides, and pick them; the pick's hit mask agrees with the image's non-background pixels.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>

#include "level5_precise_snakes.hpp"
#include "level6_all_nt.hpp"
#include "representation.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/pick.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

constexpr int kW = 480, kH = 320;

/// Three straight strands 3 units apart, every base facing the camera.
Scene facing_scene() {
  return test::facing_strands(kW, kH, 3.0f);
}

/// Top-left pixel coordinates of a world point in `view`.
glm::dvec2 pixel_of(const View& view, glm::vec3 world) {
  const glm::vec2 p = view.project(world);
  return {double(p.x), double(view.height) - double(p.y)};
}

bool background_at(const Image& img, double x, double y) {
  const std::size_t row = std::size_t(img.height - 1 - int(std::floor(y)));  // images are bottom-up
  const std::size_t at = (row * std::size_t(img.width) + std::size_t(std::floor(x))) * 4;
  return img.rgba[at] > 245 && img.rgba[at + 1] > 245 && img.rgba[at + 2] > 245;
}

/// The site of nucleotide i (strand s, k from the 5' end) at which the level draws it, in world units.
using SiteFn = std::function<glm::vec3(int s, int k, int i)>;

/// On a tube (levels 2-5) the point of nucleotide k's cross-section nearest the eye: the first surface a
/// ray meets there (the tube is convex), where the shader's c is k. The centre line itself can show
/// another nucleotide: an oblique ray meets the front surface up to r tan(angle) along the tube.
glm::vec3 facing_surface(const StrandChain& chain, std::size_t k, glm::vec3 eye) {
  const auto& p = chain.points;
  const glm::vec3 t = glm::normalize(p[std::min(k + 1, p.size() - 1)] - p[k == 0 ? 0 : k - 1]);
  glm::vec3 to_eye = eye - p[k];
  to_eye -= glm::dot(to_eye, t) * t;
  return p[k] + 0.999f * chain.radius * glm::normalize(to_eye);
}

SiteFn site_for(const Scene& scene, const View& view, float level) {
  if (level <= 5.0f && level == std::floor(level)) {
    const auto chains = level == 2.0f   ? heatbar_chains(scene, view)
                        : level == 3.0f ? schematic2d_chains(scene, view)
                        : level == 4.0f ? schematic3d_chains(scene, view)
                                        : snake_chains(scene);
    return [chains, eye = view.eye](int s, int k, int) {
      return facing_surface(chains[std::size_t(s)], std::size_t(k), eye);
    };
  }
  const auto backbone = backbone_sites(scene);
  // Between Snakes and All-NT the nucleotides grow out of the backbone; from 6 on the base, in front.
  if (level < 6.0f) return [backbone](int, int, int i) { return backbone[std::size_t(i)]; };
  return [scene](int, int, int i) {
    return scene.positions[std::size_t(i)] + AllNtStyle{}.base_offset * scene.a1[std::size_t(i)];
  };
}

/// Picks every nucleotide's site; each must be drawn (not background) and picked as itself.
void check_sites(Renderer& gl, Scene scene, float level) {
  scene.level = level;
  const Image img = gl.render(scene);
  const DrawList list = build_draw_list(scene);
  const SiteFn site = site_for(scene, list.view, level);
  int checked = 0, wrong = 0;
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const auto& nts = scene.strands[s].nucleotides;
    for (std::size_t k = 0; k < nts.size(); ++k) {
      const glm::dvec2 px = pixel_of(list.view, site(int(s), int(k), nts[k]));
      INFO("level " << level << ", strand " << s + 1 << ", from_5p " << k << " at " << px.x << ", " << px.y);
      if (px.x < 0.0 || px.y < 0.0 || px.x >= double(kW) || px.y >= double(kH)) continue;  // a tube's end
      CHECK_FALSE(background_at(img, px.x, px.y));
      const PickResult r = pick_draw_list(list, px.x, px.y);
      CHECK(r.hit);
      CHECK_FALSE(r.band);
      CHECK(r.nucleotide == nts[k]);
      wrong += r.nucleotide != nts[k];
      ++checked;
    }
  }
  CHECK(checked >= int(scene.size()) - 6);
  if (wrong) test::save_image(img, "pick_level_" + std::to_string(int(level * 10)));
}

/// Shown (not background) at (x, y) and within 2 pixels of it alike; nullopt near an edge (anti-aliasing
/// and the post-processing filters blend up to 2 pixels across one).
std::optional<bool> shown_inside(const Image& img, int x, int y) {
  const bool shown = !background_at(img, x, y);
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (!background_at(img, x + dx, y + dy) != shown) return std::nullopt;
  return shown;
}

/// The pick hits exactly where the image is not background, on a grid of points away from edges (an
/// edge is anti-aliased, and meshes are tessellated: their silhouettes differ by under a pixel).
void check_mask(Renderer& gl, Scene scene, float level) {
  scene.level = level;
  const Image img = gl.render(scene);
  const DrawList list = build_draw_list(scene);
  int points = 0, drawn = 0, disagree = 0;
  for (int y = 2; y < kH - 2; y += 3)
    for (int x = 2; x < kW - 2; x += 3) {
      const auto shown = shown_inside(img, x, y);
      if (!shown) continue;
      const bool hit = pick_draw_list(list, x, y).hit;
      ++points;
      drawn += *shown;
      disagree += *shown != hit;
    }
  INFO("level " << level << ": " << drawn << " of " << points << " grid points drawn, " << disagree
                << " disagree");
  CHECK(drawn > 50);
  CHECK(disagree == 0);
  if (disagree > 0) test::save_image(img, "pick_mask_" + std::to_string(int(level * 10)));
}

}  // namespace

TEST_CASE("pick returns the nucleotide drawn at its projected site, levels 2-7", "[gl][pick]") {
  auto gl = Renderer::create();
  const Scene scene = facing_scene();
  for (const float level : {2.0f, 3.0f, 4.0f, 5.0f, 5.5f, 6.0f, 6.5f, 7.0f}) check_sites(*gl, scene, level);
  CHECK(gl->gl_error_count() == 0);
}

TEST_CASE("pick hits where the image shows something, at every level and between levels", "[gl][pick]") {
  auto gl = Renderer::create();
  const Scene scene = facing_scene();
  for (const float level : {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.5f, 4.0f, 4.5f, 5.0f, 5.5f, 6.0f, 6.5f, 7.0f})
    check_mask(*gl, scene, level);
}

TEST_CASE("pick on the Progress Bar gives the part's status and no nucleotide", "[gl][pick]") {
  auto gl = Renderer::create();
  Scene scene = test::small_scene(kW, kH);
  scene.level = 1.0f;
  const Image img = gl->render(scene);
  const DrawList list = build_draw_list(scene);
  const auto colours = sequential_colours(scene.palette);
  const Status kParts[4] = {Status::correct, Status::single, Status::unbonded, Status::incorrect};
  int columns = 0, mismatched = 0, seen[4] = {0, 0, 0, 0};
  const double y = 0.5 * kH;
  for (int x = 0; x < kW; ++x) {
    const PickResult r = pick_draw_list(list, x, y);
    if (!r.hit) {
      CHECK(background_at(img, x, y));
      continue;
    }
    REQUIRE(r.band);
    CHECK(r.nucleotide == -1);
    // The part whose colour the image shows in this column.
    const std::size_t row = std::size_t(kH - 1 - int(y));
    const std::uint8_t* px = &img.rgba[(row * kW + std::size_t(x)) * 4];
    int nearest = 0;
    float best = 1e9f;
    for (int c = 0; c < 4; ++c) {
      const glm::vec3 d = glm::vec3(px[0], px[1], px[2]) / 255.0f - colours[std::size_t(c)];
      if (glm::dot(d, d) < best) best = glm::dot(d, d), nearest = c;
    }
    ++columns;
    ++seen[nearest];
    mismatched += kParts[nearest] != *r.band;
  }
  INFO(columns << " bar columns, " << mismatched << " show another part than picked");
  CHECK(columns == progress_bar_length_px(list.view));
  CHECK(mismatched <= 6);  // the anti-aliased edges between parts
  for (int c = 0; c < 4; ++c) CHECK(seen[c] > 0);
}

TEST_CASE("pick finds every nucleotide of Snodin's plane at levels 2 and 3", "[pick]") {
  Scene scene = test::snodin_world_scene(1280, 720);
  for (const float level : {2.0f, 3.0f}) {
    scene.level = level;
    const DrawList list = build_draw_list(scene);
    const SiteFn site = site_for(scene, list.view, level);
    std::vector<int> strand_of(scene.size(), -1);
    for (std::size_t s = 0; s < scene.strands.size(); ++s)
      for (const std::int32_t nt : scene.strands[s].nucleotides) strand_of[std::size_t(nt)] = int(s);
    // Another strand may cross over on the 2D layout (same depth): only a different nucleotide of the same
    // strand, or nothing, is wrong; crossings are few.
    int wrong = 0, crossed = 0;
    for (std::size_t s = 0; s < scene.strands.size(); ++s) {
      const auto& nts = scene.strands[s].nucleotides;
      for (std::size_t k = 0; k < nts.size(); ++k) {
        const glm::dvec2 px = pixel_of(list.view, site(int(s), int(k), nts[k]));
        const std::int32_t got = pick_draw_list(list, px.x, px.y).nucleotide;
        if (got >= 0 && strand_of[std::size_t(got)] != int(s))
          ++crossed;
        else
          wrong += got != nts[k];
      }
    }
    INFO("level " << level << ": " << crossed << " sites under another strand");
    CHECK(wrong == 0);
    CHECK(crossed <= int(scene.size()) / 50);
  }
}

TEST_CASE("pick outside the image or on the background finds nothing", "[pick]") {
  Scene scene = facing_scene();
  scene.level = 6.0f;
  for (const auto& [x, y] : {std::pair{-1.0, 10.0},
                             {10.0, -0.5},
                             {double(kW), 10.0},
                             {10.0, double(kH)},
                             {1.0, 1.0},
                             {double(kW) - 1.0, double(kH) - 1.0}}) {
    INFO(x << ", " << y);
    const PickResult r = pick(scene, x, y);
    CHECK_FALSE(r.hit);
    CHECK(r.nucleotide == -1);
  }
}
