// Pure tests of the automatic layouts (SPEC §2: Douglas-Peucker on the duplex axis; flattening).
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include <cmath>

#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/orientation.hpp"

using namespace synopset::renderer;

namespace {

/// A helix of `n` nucleotides (radius 0.6, rise 0.39, 10.5 per turn) along `axis` from `start`.
void helix(std::vector<glm::vec3>& pos, std::vector<std::int32_t>& strand, int n, glm::vec3 start,
           glm::vec3 axis) {
  const glm::vec3 u =
      std::abs(axis.z) < 0.9f ? glm::normalize(glm::cross(axis, glm::vec3(0, 0, 1))) : glm::vec3(1, 0, 0);
  const glm::vec3 v = glm::cross(axis, u);
  for (int i = 0; i < n; ++i) {
    const float a = float(i) * 6.2831853f / 10.5f;
    strand.push_back(std::int32_t(pos.size()));
    pos.push_back(start + axis * (0.39f * float(i)) + 0.6f * (std::cos(a) * u + std::sin(a) * v));
  }
}

}  // namespace

TEST_CASE("auto_layout3d simplifies a bent helix into straight segments with a corner at the bend") {
  std::vector<glm::vec3> pos;
  std::vector<std::int32_t> strand;
  helix(pos, strand, 60, {0, 0, 0}, {1, 0, 0});
  const glm::vec3 corner = glm::vec3(0.39f * 60.0f, 0, 0);
  std::vector<std::int32_t> second;
  helix(pos, second, 60, corner + glm::vec3(0, 0.39f, 0), {0, 1, 0});
  strand.insert(strand.end(), second.begin(), second.end());
  const Layout l = auto_layout3d({strand}, pos, {}, 1.5f);
  REQUIRE(l.strands.size() == 1);
  const auto& pts = l.strands[0].points;
  REQUIRE(pts.size() >= 3);
  REQUIRE(pts.size() <= 5);
  CHECK(pts.front().k == 0);
  CHECK(pts.back().k == 119);
  // One interior point sits near the bend (k about 60).
  bool near_bend = false;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) near_bend |= std::abs(pts[i].k - 60) <= 6;
  CHECK(near_bend);
  // Centred on the origin (the mean design position maps to 0); the first point is the axis average
  // over the first half turn, so within about 2 units of the first nucleotide.
  glm::vec3 mean(0.0f);
  for (const auto& p : pos) mean += p;
  mean /= float(pos.size());
  CHECK(glm::length(pts.front().p - (pos[0] - mean)) < 2.0f);
}

TEST_CASE("auto_layout2d flattens onto the best-fit plane and gives overlapping strands their lanes") {
  // Two strands on the same straight line in a tilted plane, seen in the structure's principal frame
  // (as the scene builders rotate the world): they must end up separated in 2D.
  Layout l3;
  const glm::vec3 dir = glm::normalize(glm::vec3(1, 1, 1)), side = glm::normalize(glm::vec3(1, -1, 0));
  l3.strands.push_back({{{0, -10.0f * dir}, {30, 10.0f * dir}}});
  l3.strands.push_back({{{0, -10.0f * dir}, {30, 10.0f * dir}}});
  l3.strands.push_back({{{0, -10.0f * dir + 6.0f * side}, {30, 10.0f * dir + 6.0f * side}}});
  std::vector<glm::vec3> all;
  for (const auto& s : l3.strands)
    for (const auto& p : s.points) all.push_back(p.p);
  const WorldFrame frame = principal_world_frame(all);
  for (auto& s : l3.strands)
    for (auto& p : s.points) p.p = frame.apply(p.p);
  const Layout l2 = auto_layout2d(l3);
  REQUIRE(l2.strands.size() == 3);
  float extent = 0.0f;
  for (const auto& s : l2.strands)
    for (const auto& p : s.points) {
      CHECK(p.p.z == 0.0f);
      extent = std::max({extent, std::abs(p.p.x), std::abs(p.p.y)});
    }
  CHECK(extent == Approx(1.0f).margin(0.1f));
  const float gap = glm::length(l2.strands[0].points[0].p - l2.strands[1].points[0].p);
  CHECK(gap > 0.02f);
  // The long axis of the structure becomes the layout's x axis.
  const glm::vec3 d = l2.strands[2].points[1].p - l2.strands[2].points[0].p;
  CHECK(std::abs(d.x) > 5.0f * std::abs(d.y));
}
