// Selection and status filter (issue 22 item 2), pure: which nucleotides fade, what a faded colour is,
// and which entries of a draw list change.
#include <catch2/catch.hpp>

#include <cmath>

#include "emphasis.hpp"
#include "representation.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

double hue(glm::vec3 srgb) {
  const OkLab c = srgb_to_oklab(glm::dvec3(srgb));
  return std::atan2(c.b, c.a);
}

/// Every colour a draw list can hold for a nucleotide: statuses, the first strands, bases, elements.
std::vector<glm::vec3> drawn_colours() {
  std::vector<glm::vec3> out;
  for (const Palette p : {Palette::standard, Palette::cvd})
    for (const Status s : {Status::correct, Status::incorrect, Status::unbonded, Status::single})
      out.push_back(status_colour(s, p));
  for (std::size_t i = 0; i < kDistinctStrands; ++i) out.push_back(strand_colour(i));
  for (const Base b : {Base::A, Base::C, Base::G, Base::T, Base::other}) out.push_back(base_colour(b));
  for (const char e : {'C', 'N', 'O', 'P', 'H', 'X'}) out.push_back(element_colour(e));
  return out;
}

}  // namespace

TEST_CASE("a faded colour is nearer the background and keeps its hue and is no status colour",
          "[colours][select]") {
  const glm::vec3 white = from_rgb24(kRendererBackground);
  for (const glm::vec3 c : drawn_colours()) {
    const glm::vec3 f = faded_colour(c, white);
    INFO("colour " << to_hex(c) << " faded " << to_hex(f));
    CHECK(delta_e(f, white) < delta_e(c, white));
    CHECK(delta_e_from_statuses(f) >= kMinDeltaEFadedFromStatus);
    if (oklab_chroma(c) > 0.03) CHECK(std::abs(std::remainder(hue(f) - hue(c), 6.283185307)) < 0.05);
  }
  // Over a dark background it darkens.
  const glm::vec3 dark = from_rgb24(kPageBackgrounds[0]);
  CHECK(delta_e(faded_colour(status_colour(Status::correct, Palette::standard), dark), dark) <
        delta_e(status_colour(Status::correct, Palette::standard), dark));
}

TEST_CASE("what fades: outside the selection or the status filter and nothing without either", "[select]") {
  Scene scene = test::small_scene(400, 300);  // statuses: test::pattern_status
  CHECK(detail::faded_nucleotides(scene).empty());
  scene.selected.assign(scene.size(), 0);
  CHECK(detail::faded_nucleotides(scene).empty());  // an empty selection fades nothing
  scene.selected[3] = scene.selected[4] = 1;
  auto faded = detail::faded_nucleotides(scene);
  REQUIRE(faded.size() == scene.size());
  for (std::size_t i = 0; i < faded.size(); ++i) CHECK(faded[i] == (i == 3 || i == 4 ? 0 : 1));
  // The filter alone: statuses outside fade; incorrect shows single_bonded (drawn as incorrect).
  scene.selected.clear();
  scene.status_filter = status_bit(Status::incorrect);
  faded = detail::faded_nucleotides(scene);
  for (std::size_t i = 0; i < faded.size(); ++i) {
    const Status s = scene.status[i];
    CHECK(faded[i] == (s == Status::incorrect || s == Status::single_bonded ? 0 : 1));
  }
  // Both: faded unless selected and shown.
  scene.selected.assign(scene.size(), 0);
  scene.selected[2] = scene.selected[3] = 1;  // incorrect, unbonded
  faded = detail::faded_nucleotides(scene);
  for (std::size_t i = 0; i < faded.size(); ++i) CHECK(faded[i] == (i == 2 ? 0 : 1));
  CHECK(detail::selected_status_counts(scene) == std::array<int, 5>{0, 1, 1, 0, 0});
}

TEST_CASE("fading changes only the colour entries and mesh instances of faded nucleotides", "[select]") {
  for (const float level : {2.0f, 6.0f, 7.0f}) {
    INFO("level " << level);
    Scene plain = test::small_scene(400, 300);
    for (std::size_t i = 0; i < plain.size(); ++i) {  // levels 6-7 need orientations
      plain.a1.push_back(glm::vec3(0, 0, 1));
      plain.a3.push_back(glm::vec3(1, 0, 0));
    }
    plain.level = level;
    Scene selected = plain;
    selected.selected.assign(plain.size(), 0);
    for (std::int32_t i : plain.strands[1].nucleotides) selected.selected[std::size_t(i)] = 1;
    const DrawList a = build_draw_list(plain), b = build_draw_list(selected);
    REQUIRE(a.layers.size() == b.layers.size());
    int kept = 0, faded = 0;
    for (std::size_t l = 0; l < a.layers.size(); ++l) {
      const DrawLayer &la = a.layers[l], &lb = b.layers[l];
      REQUIRE(la.inside_colours.size() == lb.inside_colours.size());
      for (std::size_t i = 0; i < la.inside_colours.size(); ++i) {
        const std::int32_t nt = i < la.colour_nucleotides.size() ? la.colour_nucleotides[i] : -1;
        if (nt < 0 || selected.selected[std::size_t(nt)]) {
          CHECK(lb.inside_colours[i] == la.inside_colours[i]);
          CHECK(lb.contour_colours[i] == la.contour_colours[i]);
          kept += nt >= 0;
        } else {
          const glm::vec3 want = faded_colour(glm::vec3(unpack_rgba(la.inside_colours[i])), a.background);
          CHECK(lb.inside_colours[i] == pack_rgba(want));
          ++faded;
        }
      }
      for (std::size_t m = 0; m < la.meshes.size(); ++m)
        for (std::size_t j = 0; j < la.meshes[m].instances.size(); ++j) {
          const auto& nts = la.meshes[m].nucleotides;
          const std::int32_t nt = j < nts.size() ? nts[j] : -1;
          const bool same = lb.meshes[m].instances[j].colour == la.meshes[m].instances[j].colour;
          CHECK(same == (nt < 0 || selected.selected[std::size_t(nt)] != 0));
        }
    }
    CHECK(kept > 0);
    CHECK(faded > 0);
  }
}

TEST_CASE("the Progress Bar adds the selection's bar below the whole with the selection's edges",
          "[select]") {
  Scene scene = test::small_scene(800, 300);
  scene.level = 1.0f;
  CHECK(build_draw_list(scene).layers.size() == 1);
  scene.selected.assign(scene.size(), 0);
  for (std::int32_t i : scene.strands[0].nucleotides) scene.selected[std::size_t(i)] = 1;
  const DrawList list = build_draw_list(scene);
  REQUIRE(list.layers.size() == 2);
  const int length = progress_bar_length_px(list.view);
  CHECK(list.layers[0].sequential_edges == sequential_edges(scene, length));
  CHECK(list.layers[1].sequential_edges == sequential_edges(detail::selected_status_counts(scene), length));
  CHECK(list.layers[1].sequential_edges != list.layers[0].sequential_edges);
  // A status filter fades the parts of the other statuses in both bars.
  scene.status_filter = status_bit(Status::correct);
  const DrawList filtered = build_draw_list(scene);
  const auto colours = sequential_colours(scene.palette);
  for (const DrawLayer& layer : filtered.layers) {
    CHECK(layer.sequential_colours[0] == colours[0]);
    for (int k = 1; k < 4; ++k)
      CHECK(layer.sequential_colours[k] == faded_colour(colours[k], scene.background));
  }
}
