// Pure tests of the dataset's world frame (principal axes), the Kabsch fit and the projected-extent
// camera (issue 18): a plane and a rod written at a random orientation fill the 1280x720 frame.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <utility>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/renderer/view.hpp"

using namespace synopset::renderer;

namespace {

glm::mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  const glm::vec3 axis = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)));
  const float angle = std::uniform_real_distribution<float>(0.3f, 3.0f)(rng);
  return glm::mat3(glm::rotate(glm::mat4(1.0f), angle, axis));
}

/// A sheet of `nx` x `ny` points spaced 1 apart in the xy plane, a little thickness noise in z, and a
/// few extra points on one corner so the set has a definite third moment.
std::vector<glm::vec3> plane_points(int nx, int ny, std::mt19937& rng) {
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  std::vector<glm::vec3> out;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) out.push_back({float(i) - 0.5f * nx, float(j) - 0.5f * ny, jitter(rng)});
  for (int k = 0; k < 20; ++k) out.push_back({0.5f * nx - 1.0f, 0.5f * ny - 1.0f, 0.0f});
  return out;
}

/// A double helix-like rod: `n` points along x, radius 1, 10.5 per turn.
std::vector<glm::vec3> rod_points(int n) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < n; ++i) {
    const float a = float(i) * 6.2831853f / 10.5f;
    out.push_back({0.39f * float(i), std::cos(a), std::sin(a)});
    out.push_back({0.39f * float(i), -std::cos(a), -std::sin(a)});
  }
  return out;
}

std::vector<glm::vec3> transformed(const std::vector<glm::vec3>& pts, const glm::mat3& q, glm::vec3 shift) {
  std::vector<glm::vec3> out;
  for (const auto& p : pts) out.push_back(q * p + shift);
  return out;
}

float max_abs_diff(const glm::mat3& a, const glm::mat3& b) {
  float d = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

/// Fraction of the limiting image side the points' projected bounding box spans (the larger of its
/// width / image width and height / image height) for the camera at w x h.
float coverage(const std::vector<glm::vec3>& pts, const Camera& c, int w, int h) {
  const View v = make_view(c, w, h, bounding_radius(pts) + glm::length(c.target));
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (const auto& p : pts) {
    const glm::vec2 px = v.project(p);
    lo = glm::min(lo, px);
    hi = glm::max(hi, px);
  }
  CHECK(lo.x >= 0.0f);  // and nothing leaves the image
  CHECK(lo.y >= 0.0f);
  CHECK(hi.x <= float(w));
  CHECK(hi.y <= float(h));
  return std::max((hi.x - lo.x) / float(w), (hi.y - lo.y) / float(h));
}

/// The world frame applied as the builders apply it, then the one-shot automatic camera at the front.
float framed_coverage(std::vector<glm::vec3> pts, int w, int h) {
  const WorldFrame frame = principal_world_frame(pts);
  rotate_points(frame.rotation, frame.centre, pts);
  const Camera c = fit_camera(Camera{}, pts, float(w) / float(h));
  return coverage(pts, c, w, h);
}

}  // namespace

TEST_CASE("principal_frame is a proper rotation that lays a plane flat and wide", "[orientation]") {
  std::mt19937 rng(7);
  const auto sheet = plane_points(60, 24, rng);
  const glm::mat3 q = random_rotation(rng);
  const auto tilted = transformed(sheet, q, {40.0f, -12.0f, 7.0f});
  const glm::mat3 r = principal_frame(tilted);
  CHECK(glm::determinant(r) == Approx(1.0f).margin(1e-5f));
  CHECK(max_abs_diff(glm::transpose(r) * r, glm::mat3(1.0f)) < 1e-5f);
  // The sheet's long side (its x) maps to +-x, its normal (z) to +-z.
  CHECK(std::abs((r * (q * glm::vec3(1, 0, 0))).x) > 0.999f);
  CHECK(std::abs((r * (q * glm::vec3(0, 0, 1))).z) > 0.999f);
  // Deterministic signs: the same shape at another orientation gets the same frame relative to it
  // (R' Q' = R Q), so every view of a dataset is repeatable; and the same points give the same R.
  const glm::mat3 q2 = random_rotation(rng);
  const glm::mat3 r2 = principal_frame(transformed(sheet, q2, {-5.0f, 3.0f, 100.0f}));
  CHECK(max_abs_diff(r2 * q2, r * q) < 1e-4f);
  CHECK(max_abs_diff(principal_frame(tilted), r) == 0.0f);
}

TEST_CASE("principal_frame puts a rod along x", "[orientation]") {
  std::mt19937 rng(11);
  const glm::mat3 q = random_rotation(rng);
  const glm::mat3 r = principal_frame(transformed(rod_points(300), q, {3.0f, 4.0f, 5.0f}));
  CHECK(glm::determinant(r) == Approx(1.0f).margin(1e-5f));
  CHECK(std::abs((r * (q * glm::vec3(1, 0, 0))).x) > 0.9999f);
  CHECK(principal_frame({}) == glm::mat3(1.0f));
  CHECK(principal_frame({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}) == glm::mat3(1.0f));
}

TEST_CASE("kabsch_rotation recovers a known rotation, also of coplanar and collinear sets", "[orientation]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  std::vector<glm::vec3> cloud, flat, line;
  for (int i = 0; i < 50; ++i) {
    cloud.push_back({u(rng), u(rng), u(rng)});
    flat.push_back({u(rng), u(rng), 0.0f});
    line.push_back({u(rng), 0.0f, 0.0f});
  }
  for (int trial = 0; trial < 5; ++trial) {
    const glm::mat3 q = random_rotation(rng);
    const glm::vec3 shift(u(rng), u(rng), u(rng));
    CHECK(max_abs_diff(kabsch_rotation(cloud, transformed(cloud, q, shift)), q) < 1e-5f);
    CHECK(max_abs_diff(kabsch_rotation(flat, transformed(flat, q, shift)), q) < 1e-5f);
    const glm::mat3 k = kabsch_rotation(line, transformed(line, q, shift));
    CHECK(glm::determinant(k) == Approx(1.0f).margin(1e-5f));
    CHECK(glm::distance(k * glm::vec3(1, 0, 0), q * glm::vec3(1, 0, 0)) < 1e-5f);
  }
  // A mirror image is never answered with a reflection.
  std::vector<glm::vec3> mirrored = cloud;
  for (auto& p : mirrored) p.z = -p.z;
  CHECK(glm::determinant(kabsch_rotation(cloud, mirrored)) == Approx(1.0f).margin(1e-5f));
}

TEST_CASE("the automatic camera fills 80 % of the limiting side with a plane and a rod",
          "[orientation][camera]") {
  std::mt19937 rng(5);
  const int w = 1280, h = 720;
  const auto sheet = transformed(plane_points(80, 30, rng), random_rotation(rng), {20.0f, 10.0f, -30.0f});
  const auto rod = transformed(rod_points(600), random_rotation(rng), {-15.0f, 2.0f, 8.0f});
  const float c_sheet = framed_coverage(sheet, w, h), c_rod = framed_coverage(rod, w, h);
  INFO("plane " << c_sheet << ", rod " << c_rod);
  CHECK(c_sheet >= 0.8f);
  CHECK(c_rod >= 0.8f);
  // What the bounding-sphere fit of the unrotated rod gave before: far less of the frame.
  Camera old;
  old.target = centroid(rod);
  old.distance = fit_distance(1.08f * (bounding_radius(rod) + 1.0f), old.fov_y_deg, float(w) / float(h));
  CHECK(coverage(rod, old, w, h) < 0.8f);
}

TEST_CASE("in portrait the automatic camera still fills 80 % of the limiting side", "[orientation][camera]") {
  // Taller than wide: the long axis stays along x (across the narrow side), which then limits the fit.
  std::mt19937 rng(5);
  const auto sheet = transformed(plane_points(80, 30, rng), random_rotation(rng), {20.0f, 10.0f, -30.0f});
  const auto rod = transformed(rod_points(600), random_rotation(rng), {-15.0f, 2.0f, 8.0f});
  for (const auto& [w, h] : {std::pair{720, 1280}, std::pair{480, 1000}}) {
    const float c_sheet = framed_coverage(sheet, w, h), c_rod = framed_coverage(rod, w, h);
    INFO(w << "x" << h << ": plane " << c_sheet << ", rod " << c_rod);
    CHECK(c_sheet >= 0.8f);
    CHECK(c_rod >= 0.8f);
  }
}

TEST_CASE("fit_distance_projected is exact for the perspective camera", "[camera]") {
  // Two points on the image plane's x axis, 10 units either side: with a 90 degree horizontal field
  // of view (aspect 1) and no margin they fit at distance 10.
  Camera c;
  c.fov_y_deg = 90.0f;
  const std::vector<glm::vec3> pts = {{-10, 0, 0}, {10, 0, 0}};
  CHECK(fit_distance_projected(pts, c, 1.0f, 1.0f, 0.0f) == Approx(10.0f));
  // A point nearer the eye (z = +5) needs 5 more.
  CHECK(fit_distance_projected({{10, 0, 5}}, c, 1.0f, 1.0f, 0.0f) == Approx(15.0f));
}
