// Selection and status filter (issue 22 item 2) as drawn: only what lies outside them changes, pulled
// toward the background; the Progress Bar adds the selection's own bar.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <glm/glm.hpp>

#include "emphasis.hpp"
#include "representation.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/pick.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

constexpr int kW = 480, kH = 320;

Renderer& shared_renderer() {
  static std::unique_ptr<Renderer> r = Renderer::create(RendererOptions{});
  return *r;
}

/// Three straight strands 4 units apart, bases facing the camera, with straight schematics where they lie.
Scene three_strands() {
  Scene scene = test::facing_strands(kW, kH, 4.0f);
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const auto& nts = scene.strands[s].nucleotides;
    const float y = 0.5f * (1.0f - float(s));
    scene.layout2d.strands.push_back({{{0, {-0.8f, y, 0.0f}}, {9, {0.8f, y, 0.0f}}}});
    scene.layout3d.strands.push_back(
        {{{0, scene.positions[std::size_t(nts.front())]}, {9, scene.positions[std::size_t(nts.back())]}}});
  }
  return scene;
}

glm::vec3 colour_at(const Image& img, int x, int y_top) {
  const auto* p = img.pixel(x, img.height - 1 - y_top);
  return glm::vec3(p[0], p[1], p[2]);
}

/// What the image shows on a grid of every kStep-th pixel: -1 background, 0 a nucleotide drawn as usual,
/// 1 a faded one, 2 a primitive of no nucleotide; with box counts of each class (a summed-area table).
constexpr int kStep = 2;
struct ClassGrid {
  int w = kW / kStep, h = kH / kStep;
  std::vector<int> cls;
  std::array<std::vector<int>, 4> sums;  ///< per class + 1, (w + 1) x (h + 1)

  ClassGrid(const DrawList& list, const std::vector<std::uint8_t>& faded) : cls(std::size_t(w * h)) {
    for (auto& s : sums) s.assign(std::size_t((w + 1) * (h + 1)), 0);
    for (int gy = 0; gy < h; ++gy)
      for (int gx = 0; gx < w; ++gx) {
        const PickResult r = pick_draw_list(list, double(gx * kStep) + 0.5, double(gy * kStep) + 0.5);
        const int k = !r.hit ? -1 : r.nucleotide < 0 ? 2 : faded[std::size_t(r.nucleotide)] ? 1 : 0;
        cls[std::size_t(gy * w + gx)] = k;
        for (int c = 0; c < 4; ++c)
          sums[std::size_t(c)][std::size_t((gy + 1) * (w + 1) + gx + 1)] =
              (k + 1 == c) + sum_at(c, gx, gy + 1) + sum_at(c, gx + 1, gy) - sum_at(c, gx, gy);
      }
  }
  int sum_at(int c, int x, int y) const { return sums[std::size_t(c)][std::size_t(y * (w + 1) + x)]; }
  /// Cells of class k within r cells of (gx, gy), the box clipped to the grid.
  int around(int k, int gx, int gy, int r) const {
    const int x0 = std::max(gx - r, 0), y0 = std::max(gy - r, 0);
    const int x1 = std::min(gx + r + 1, w), y1 = std::min(gy + r + 1, h);
    return sum_at(k + 1, x1, y1) - sum_at(k + 1, x0, y1) - sum_at(k + 1, x1, y0) + sum_at(k + 1, x0, y0);
  }
};

struct Comparison {
  int kept = 0, kept_same = 0, faded = 0, faded_closer = 0, background = 0, background_same = 0;
  float kept_max_diff = 0.0f;
};

/// Compares `plain` (nothing faded) with `emphasised`: what is drawn as usual and lies more than kReach
/// pixels from anything else drawn must be the same (nearer, the anti-aliasing filter's reach along an
/// edge may blend in a faded neighbour); what is faded, with only faded pixels within kStep, must be
/// nearer the background; the background away from anything drawn must stay.
Comparison compare(const Scene& emphasised_scene, const Image& plain, const Image& emphasised) {
  constexpr int kReach = 5;  // grid cells (10 px)
  const auto faded = detail::faded_nucleotides(emphasised_scene);
  REQUIRE(faded.size() == emphasised_scene.size());
  const ClassGrid grid(build_draw_list(emphasised_scene), faded);
  const glm::vec3 bg = emphasised_scene.background * 255.0f;
  Comparison c;
  for (int gy = 0; gy < grid.h; ++gy)
    for (int gx = 0; gx < grid.w; ++gx) {
      const int k = grid.cls[std::size_t(gy * grid.w + gx)];
      const glm::vec3 a = colour_at(plain, gx * kStep, gy * kStep),
                      b = colour_at(emphasised, gx * kStep, gy * kStep);
      const glm::vec3 d = glm::abs(a - b);
      if (k == -1 &&
          grid.around(0, gx, gy, kReach) + grid.around(1, gx, gy, kReach) + grid.around(2, gx, gy, kReach) ==
              0) {
        ++c.background;
        c.background_same += a == b;
      } else if (k == 0 && grid.around(1, gx, gy, kReach) + grid.around(2, gx, gy, kReach) == 0) {
        ++c.kept;
        c.kept_same += a == b;
        c.kept_max_diff = std::max({c.kept_max_diff, d.r, d.g, d.b});
      } else if (k == 1 && grid.around(1, gx, gy, 1) == 9) {
        ++c.faded;
        c.faded_closer += glm::distance(b, bg) < glm::distance(a, bg) - 2.0f;
      }
    }
  return c;
}

void check_comparison(const Comparison& c, float level) {
  INFO("level " << level << ": kept " << c.kept << " (same " << c.kept_same << ", max diff "
                << c.kept_max_diff << "), faded " << c.faded << " (closer " << c.faded_closer
                << "), background " << c.background << " (same " << c.background_same << ")");
  CHECK(c.kept >= 20);
  CHECK(c.faded >= 20);
  CHECK(c.kept_same == c.kept);
  CHECK(c.faded_closer >= c.faded * 95 / 100);
  CHECK(c.background_same == c.background);
}

}  // namespace

TEST_CASE("a selected strand is drawn as without a selection and the rest fades toward the background",
          "[gl][select]") {
  for (const float level : {1.5f, 2.0f, 3.0f, 4.0f, 4.5f, 5.0f, 5.5f, 6.0f, 6.5f, 7.0f}) {
    Scene plain = three_strands();
    plain.level = level;
    Scene selected = plain;
    selected.selected.assign(plain.size(), 0);
    for (std::int32_t i : plain.strands[1].nucleotides) selected.selected[std::size_t(i)] = 1;
    const Image a = shared_renderer().render(plain);
    const Image b = shared_renderer().render(selected);
    const Comparison c = compare(selected, a, b);
    check_comparison(c, level);
    if (c.kept_same != c.kept || c.faded_closer < c.faded * 95 / 100)
      test::save_image(b, "selection_level_" + std::to_string(int(level * 10)));
  }
}

TEST_CASE("a status filter fades every nucleotide of another status", "[gl][select]") {
  for (const float level : {2.0f, 5.0f, 6.0f}) {
    Scene plain = three_strands();
    plain.level = level;
    Scene filtered = plain;
    filtered.status_filter = status_bit(Status::correct) | status_bit(Status::unbonded);
    const Comparison c =
        compare(filtered, shared_renderer().render(plain), shared_renderer().render(filtered));
    check_comparison(c, level);
  }
}

TEST_CASE("a selection of every nucleotide draws the image of no selection", "[gl][select]") {
  Scene plain = three_strands();
  plain.level = 6.0f;
  Scene all = plain;
  all.selected.assign(plain.size(), 1);
  CHECK(shared_renderer().render(all).rgba == shared_renderer().render(plain).rgba);
  Scene none = plain;
  none.selected.assign(plain.size(), 0);  // nothing selected: nothing faded
  CHECK(shared_renderer().render(none).rgba == shared_renderer().render(plain).rgba);
}

TEST_CASE("the Progress Bar shows the selection's own bar with the selection's status proportions",
          "[gl][select]") {
  Scene plain = test::small_scene(800, 300);
  plain.level = 1.0f;
  Scene selected = plain;
  selected.selected.assign(plain.size(), 0);
  // Strand 1 (12 nucleotides) has other status proportions than the whole (the test can tell the bars apart).
  for (std::int32_t i : plain.strands[0].nucleotides) selected.selected[std::size_t(i)] = 1;
  const Image a = shared_renderer().render(plain);
  const Image b = shared_renderer().render(selected);
  const View view = scene_view(selected);
  auto row_of = [&](const StrandChain& chain) {
    return int(std::floor(float(view.height) - view.project(chain.points.front()).y));
  };
  const int whole_row = row_of(progress_bar_chain(selected, view));
  const int selection_row = row_of(progress_bar_chain(selected, view, kSelectionBarOffset));
  REQUIRE(selection_row > whole_row + 10);  // below the whole bar (rows count from the top)
  // The whole bar is as before.
  int whole_changed = 0, background_covered = 0;
  for (int x = 0; x < a.width; ++x) {
    whole_changed += colour_at(a, x, whole_row) != colour_at(b, x, whole_row);
    background_covered += colour_at(a, x, selection_row) != glm::vec3(255.0f);
  }
  CHECK(whole_changed == 0);
  CHECK(background_covered == 0);  // without a selection nothing is drawn there
  // The selection's bar: where there was background, parts whose widths are the selection's statuses.
  const auto sequential = sequential_colours(selected.palette);
  std::array<int, 4> columns{};
  int drawn = 0;
  for (int x = 0; x < b.width; ++x) {
    const glm::vec3 c = colour_at(b, x, selection_row);
    if (c == glm::vec3(255.0f)) continue;
    ++drawn;
    int best = 0;
    for (int k = 1; k < 4; ++k)
      if (glm::distance(c, sequential[k] * 255.0f) < glm::distance(c, sequential[best] * 255.0f)) best = k;
    ++columns[best];
  }
  const auto counts = detail::selected_status_counts(selected);
  const int length = progress_bar_length_px(view);
  const auto expected = bar_columns({counts[0], counts[3], counts[2], counts[1] + counts[4]}, length);
  INFO("drawn " << drawn << " of " << length << "; columns " << columns[0] << " " << columns[1] << " "
                << columns[2] << " " << columns[3] << ", expected " << expected[0] << " " << expected[1]
                << " " << expected[2] << " " << expected[3]);
  CHECK(std::abs(drawn - length) <= 1);
  // A column where two parts meet may be blended by the anti-aliasing.
  for (int k = 0; k < 4; ++k) CHECK(std::abs(columns[k] - expected[k]) <= 2);
  const auto whole = status_counts(selected);
  const auto whole_columns = bar_columns({whole[0], whole[3], whole[2], whole[1] + whole[4]}, length);
  CHECK(whole_columns != expected);
  if (std::abs(drawn - length) > 1) test::save_image(b, "selection_progress_bar");
}

TEST_CASE("a status filter fades the Progress Bar's other parts", "[gl][select]") {
  Scene plain = test::small_scene(800, 300);
  plain.level = 1.0f;
  Scene filtered = plain;
  filtered.status_filter = status_bit(Status::correct);
  const Image a = shared_renderer().render(plain);
  const Image b = shared_renderer().render(filtered);
  const int row = 150;
  int kept = 0, faded = 0;
  const glm::vec3 green = status_colour(Status::correct, plain.palette) * 255.0f;
  for (int x = 0; x < a.width; ++x) {
    const glm::vec3 ca = colour_at(a, x, row), cb = colour_at(b, x, row);
    if (ca == glm::vec3(255.0f)) continue;
    if (glm::distance(ca, green) < 3.0f) {
      kept += ca == cb;
    } else if (glm::distance(cb, glm::vec3(255.0f)) < glm::distance(ca, glm::vec3(255.0f)) - 2.0f) {
      ++faded;
    }
  }
  // The small scene's bar is 40 % correct: the green part stays, the rest fades (edges aside).
  const int length = progress_bar_length_px(scene_view(plain));
  CHECK(kept >= int(0.4f * float(length)) - 4);
  CHECK(faded >= int(0.6f * float(length)) - 10);
}
