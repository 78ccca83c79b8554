// Pure tests of the level 1-4 geometry (no GL).
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include "representation.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

TEST_CASE("Schematic-2D: inverse projection puts every layout point on its fitted pixel") {
  Scene scene = test::snodin_scene(1280, 720);
  scene.level = 3.0f;
  const View view = scene_view(scene);
  const auto chains = schematic2d_chains(scene, view);
  const Fit2d fit = fit_layout2d(scene.layout2d, 1280, 720);
  int checked = 0;
  for (std::size_t s = 0; s < scene.strands.size(); ++s)
    for (const auto& p : scene.layout2d.strands[s].points) {
      const glm::vec2 want = fit.to_pixels(glm::vec2(p.p));
      const glm::vec2 got = view.project(chains[s].points[p.k]);
      CHECK(glm::length(got - want) < 0.01f);
      ++checked;
    }
  CHECK(checked > 40);
}

TEST_CASE("Heatbar Array: one bar per strand in the user's order, nucleotides 5'->3' left to right") {
  Scene scene = test::small_scene(800, 600);
  scene.strand_order = {2, 0, 1};
  scene.level = 2.0f;
  const View view = scene_view(scene);
  const auto chains = heatbar_chains(scene, view);
  REQUIRE(chains.size() == 3);
  for (std::size_t s = 0; s < 3; ++s) {
    REQUIRE(chains[s].points.size() == scene.strands[s].nucleotides.size());
    for (std::size_t k = 1; k < chains[s].points.size(); ++k)
      CHECK(view.project(chains[s].points[k]).x > view.project(chains[s].points[k - 1]).x);
  }
  // Strand 2 comes first: it starts at the top-left; strand 0 follows it.
  const glm::vec2 first = view.project(chains[2].points[0]), second = view.project(chains[0].points[0]);
  CHECK((first.y > second.y + 1.0f || (std::abs(first.y - second.y) < 1.0f && first.x < second.x)));
}

TEST_CASE("Progress Bar: one chain over all nucleotides, centred") {
  Scene scene = test::small_scene(800, 600);
  const View view = scene_view(scene);
  const StrandChain bar = progress_bar_chain(scene, view);
  CHECK(bar.points.size() == 40);
  const glm::vec2 a = view.project(bar.points.front()), b = view.project(bar.points.back());
  const float r_px = bar.radius / view.world_per_pixel(view.depth_of(bar.points[0]));
  CHECK((a.x - r_px + b.x + r_px) * 0.5f == Approx(400.0f).margin(0.01));
  CHECK(a.y == Approx(300.0f).margin(0.01));
}

TEST_CASE("sequential edges follow the status counts") {
  // pattern per 10: 4 correct, 1 single, 3 unbonded, 1 incorrect + 1 single_bonded (drawn as incorrect)
  Scene scene = test::small_scene(100, 100);
  const glm::vec4 e = sequential_edges(scene, 1000);
  CHECK(e.x == Approx(0.4f));
  CHECK(e.y == Approx(0.5f));
  CHECK(e.z == Approx(0.8f));
}

TEST_CASE("bar columns: every non-zero count gets at least 2 columns and the columns fill the bar") {
  // 2 misbonded of 768 on a 269-pixel bar (0.7 px by proportion) and on a 1075-pixel one (2.8 px).
  CHECK(bar_columns({766, 0, 0, 2}, 269) == std::array<int, 4>{267, 0, 0, 2});
  CHECK(bar_columns({766, 0, 0, 2}, 1075) == std::array<int, 4>{1072, 0, 0, 3});
  // Exact proportions stay exact; zero counts get nothing.
  CHECK(bar_columns({4, 1, 3, 2}, 1000) == std::array<int, 4>{400, 100, 300, 200});
  CHECK(bar_columns({0, 0, 5, 0}, 50) == std::array<int, 4>{0, 0, 50, 0});
  // No nucleotides: a grey bar.
  CHECK(bar_columns({0, 0, 0, 0}, 10) == std::array<int, 4>{0, 0, 10, 0});
  // Too narrow for the minimums: plain rounding, still the whole width.
  CHECK(bar_columns({1, 1, 1, 100}, 5) == std::array<int, 4>{0, 0, 0, 5});
  // Many sizes and mixes: the rule max(2, round(k / N * width)) +- 1, where only parts above the
  // minimum pay for the minimums.
  for (int width : {20, 64, 269, 538, 1075, 1613})
    for (const std::array<int, 4>& counts : std::vector<std::array<int, 4>>{{766, 0, 0, 2},
                                                                            {1, 766, 0, 1},
                                                                            {300, 1, 466, 1},
                                                                            {0, 1, 0, 767},
                                                                            {192, 192, 192, 192},
                                                                            {5, 7, 11, 745},
                                                                            {1, 1, 1, 1}}) {
      const auto cols = bar_columns(counts, width);
      const int n = counts[0] + counts[1] + counts[2] + counts[3];
      int sum = 0, boosted = 0;
      for (int i = 0; i < 4; ++i) {
        const double ideal = double(counts[i]) * width / n;
        if (counts[i] > 0 && ideal < 2.0) boosted += int(std::ceil(2.0 - ideal));
      }
      for (int i = 0; i < 4; ++i) {
        INFO("width " << width << " counts " << counts[0] << " " << counts[1] << " " << counts[2] << " "
                      << counts[3] << " part " << i << ": " << cols[i]);
        sum += cols[i];
        const double ideal = double(counts[i]) * width / n;
        const int target = counts[i] > 0 ? std::max(2, int(std::lround(ideal))) : 0;
        if (counts[i] == 0) CHECK(cols[i] == 0);
        if (counts[i] > 0) CHECK(cols[i] >= 2);
        CHECK(std::abs(cols[i] - target) <= 1 + (ideal >= 2.0 ? boosted : 0));
      }
      CHECK(sum == width);
    }
}

TEST_CASE("every level 1-4 builds, and levels outside [1, 7] are refused") {
  Scene scene = test::snodin_scene(640, 360);
  for (float level : {1.0f, 2.0f, 3.0f, 4.0f}) {
    scene.level = level;
    const DrawList list = build_draw_list(scene);
    REQUIRE(list.layers.size() == 1);
    CHECK(!list.layers[0].spheres.empty());
  }
  scene.level = 0.5f;
  CHECK_THROWS_AS(build_draw_list(scene), std::invalid_argument);
  scene.level = 7.5f;
  CHECK_THROWS_AS(build_draw_list(scene), std::invalid_argument);
}
