// Pure tests of Ballchain sampling and culling.
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include "synopset/renderer/ballchain.hpp"
#include "synopset/renderer/view.hpp"

using namespace synopset::renderer;

namespace {
ChainSpec straight(int n, float pitch, float radius) {
  ChainSpec c;
  for (int i = 0; i < n; ++i) {
    c.points.push_back({float(i) * pitch, 0.0f, 0.0f});
    c.c.push_back(float(i));
  }
  c.smooth = false;
  c.radius = radius;
  c.inside.assign(n, pack_rgba({1, 0, 0}));
  c.contour.assign(n, pack_rgba({0, 1, 0}));
  return c;
}
View front_view() {
  return make_view(front_camera(20.0f, 800, 600), 800, 600, 20.0f);
}
}  // namespace

TEST_CASE("straight chains are sampled at the spacing, whatever the control point density") {
  const ChainSpec c = straight(101, 0.1f, 1.0f);  // 10 units long, control points every 0.1
  DrawLayer layer;
  append_ballchain(c, front_view(), layer);
  // spacing 0.6 * radius -> about 10 / 0.6 + 2 spheres, not one per control point
  CHECK(layer.spheres.size() >= 17);
  CHECK(layer.spheres.size() <= 20);
  REQUIRE(layer.chains.size() == 1);
  CHECK(layer.chains[0].colour_count == 101);
  CHECK(layer.chains[0].c_min == 0.0f);
  CHECK(layer.chains[0].c_max == 100.0f);
  CHECK(layer.chains[0].cap == Approx(10.0f));  // radius 1 = 10 nucleotide steps
  // c grows with x at 10 per unit, and the first and last spheres sit on the ends.
  CHECK(layer.spheres.front().centre_radius.x == 0.0f);
  CHECK(layer.spheres.back().centre_radius.x == Approx(10.0f));
  for (const auto& s : layer.spheres) {
    CHECK(s.dc_dworld_c.x == Approx(10.0f));
    CHECK(s.dc_dworld_c.w == Approx(s.centre_radius.x * 10.0f).margin(1e-3));
  }
}

TEST_CASE("sharp bends always get a sphere at the corner") {
  ChainSpec c;
  c.points = {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}};
  c.c = {0, 10, 20};
  c.smooth = false;
  const auto samples = sample_chain(c, 0.7f);
  bool corner = false;
  for (const auto& s : samples) corner |= glm::length(s.p - glm::vec3(3, 0, 0)) < 1e-5f;
  CHECK(corner);
  CHECK(samples.back().c == 20.0f);
}

TEST_CASE("smooth chains pass through their control points (within half a sample step)") {
  ChainSpec c;
  c.points = {{0, 0, 0}, {2, 1, 0}, {4, 0, 0}, {6, 1, 0}};
  c.c = {0, 1, 2, 3};
  c.smooth = true;
  const auto samples = sample_chain(c, 0.05f);
  for (const auto& cp : c.points) {
    float best = 1e9f;
    for (const auto& s : samples) best = std::min(best, glm::length(s.p - cp));
    CHECK(best <= 0.5f * 0.05f + 1e-4f);
  }
}

TEST_CASE("spheres outside the view are culled") {
  ChainSpec c = straight(2, 1.0f, 0.5f);
  c.points = {{1000, 0, 0}, {1001, 0, 0}};
  DrawLayer layer;
  append_ballchain(c, front_view(), layer);
  CHECK(layer.spheres.empty());
  CHECK(layer.chains.size() == 1);
}
