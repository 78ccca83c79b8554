// Principal-axes frame and rigid (Kabsch) fits of point sets (issue 18): one rotation per dataset that
// shows the structure flat and wide, and the rotation that aligns a layout with the structure.
#include "synopset/renderer/orientation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace synopset::renderer {
namespace {

glm::dvec3 mean_of(const std::vector<glm::vec3>& points) {
  glm::dvec3 sum(0.0);
  for (const glm::vec3& p : points) sum += glm::dvec3(p);
  return points.empty() ? sum : sum / double(points.size());
}

/// +1 or -1: the side of `axis` with the larger third moment, else the side its largest component
/// points to (symmetric sets), so the same points always give the same sign.
double axis_sign(const std::vector<glm::vec3>& points, glm::dvec3 mean, glm::dvec3 axis) {
  double third = 0.0, scale = 0.0;
  for (const glm::vec3& p : points) {
    const double u = glm::dot(glm::dvec3(p) - mean, axis);
    third += u * u * u;
    scale += std::abs(u * u * u);
  }
  if (std::abs(third) > 1e-6 * scale) return third > 0.0 ? 1.0 : -1.0;
  int big = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(axis[d]) > std::abs(axis[big]) + 1e-9) big = d;
  return axis[big] >= 0.0 ? 1.0 : -1.0;
}

/// Some unit vector perpendicular to `v` (deterministic).
glm::dvec3 perpendicular(glm::dvec3 v) {
  const glm::dvec3 other = std::abs(v.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(v, other));
}

}  // namespace

std::array<glm::dvec3, 3> symmetric_eigenvectors(glm::dmat3 a, glm::dvec3* values) {
  glm::dmat3 v(1.0);
  double norm = 0.0;
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) norm += a[q][p] * a[q][p];
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q) off += a[q][p] * a[q][p];
    if (off <= 1e-32 * norm) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(a[q][p]) < 1e-300) continue;
        const double theta = 0.5 * std::atan2(2.0 * a[q][p], a[q][q] - a[p][p]);
        const double c = std::cos(theta), s = std::sin(theta);
        glm::dmat3 r(1.0);
        r[p][p] = c, r[q][q] = c, r[q][p] = s, r[p][q] = -s;
        a = glm::transpose(r) * a * r;
        v = v * r;
      }
  }
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return a[i][i] > a[j][j]; });
  if (values) *values = {a[order[0]][order[0]], a[order[1]][order[1]], a[order[2]][order[2]]};
  return {v[order[0]], v[order[1]], v[order[2]]};
}

glm::mat3 principal_frame(const std::vector<glm::vec3>& points) {
  if (points.size() < 3) return glm::mat3(1.0f);
  const glm::dvec3 mean = mean_of(points);
  glm::dmat3 cov(0.0);
  for (const glm::vec3& p : points) {
    const glm::dvec3 d = glm::dvec3(p) - mean;
    cov += glm::outerProduct(d, d);
  }
  glm::dvec3 values;
  auto axes = symmetric_eigenvectors(cov, &values);
  if (!(values[0] > 0.0)) return glm::mat3(1.0f);
  axes[0] *= axis_sign(points, mean, axes[0]);
  axes[1] *= axis_sign(points, mean, axes[1]);
  axes[2] = glm::cross(axes[0], axes[1]);
  // Rows are the axes: R (p - m) has the components of p - m along them.
  return glm::mat3(glm::transpose(glm::dmat3(axes[0], axes[1], axes[2])));
}

WorldFrame principal_world_frame(const std::vector<glm::vec3>& design_positions) {
  return {principal_frame(design_positions), centroid(design_positions)};
}

glm::mat3 kabsch_rotation(const std::vector<glm::vec3>& from, const std::vector<glm::vec3>& to) {
  const std::size_t n = std::min(from.size(), to.size());
  if (n < 2) return glm::mat3(1.0f);
  const glm::dvec3 cf = mean_of(from), ct = mean_of(to);
  // M = sum (to - ct)(from - cf)^T; the best rotation is the orthogonal polar factor of M, made proper.
  glm::dmat3 m(0.0);
  for (std::size_t i = 0; i < n; ++i)
    m += glm::outerProduct(glm::dvec3(to[i]) - ct, glm::dvec3(from[i]) - cf);
  glm::dvec3 s2;
  auto b = symmetric_eigenvectors(glm::transpose(m) * m, &s2);
  const double tiny = 1e-12 * std::max(s2[0], 1e-300);
  if (!(s2[0] > 0.0)) return glm::mat3(1.0f);
  glm::dvec3 a0 = glm::normalize(m * b[0]);
  glm::dvec3 a1 = s2[1] > tiny ? m * b[1] : glm::dvec3(0.0);
  a1 -= glm::dot(a1, a0) * a0;  // collinear sets: any perpendicular completes a minimiser
  a1 = glm::length(a1) > 1e-12 ? glm::normalize(a1) : perpendicular(a0);
  if (glm::length(b[1] - glm::dot(b[1], b[0]) * b[0]) < 1e-12) b[1] = perpendicular(b[0]);
  b[2] = glm::cross(b[0], b[1]);  // a proper B, and with a2 = a0 x a1 a proper A: det(A B^T) = +1
  const glm::dvec3 a2 = glm::cross(a0, a1);
  const glm::dmat3 q =
      glm::outerProduct(a0, b[0]) + glm::outerProduct(a1, b[1]) + glm::outerProduct(a2, b[2]);
  return glm::mat3(q);
}

float rmsd(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return 0.0f;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 d = glm::dvec3(a[i]) - glm::dvec3(b[i]);
    sum += glm::dot(d, d);
  }
  return float(std::sqrt(sum / double(n)));
}

glm::vec3 centroid(const std::vector<glm::vec3>& points) {
  return glm::vec3(mean_of(points));
}

void rotate_points(const glm::mat3& rotation, glm::vec3 centre, std::vector<glm::vec3>& points) {
  for (glm::vec3& p : points) p = rotation * (p - centre);
}

void orient_scene(const glm::mat3& rotation, glm::vec3 centre, Scene& scene) {
  rotate_points(rotation, centre, scene.positions);
  rotate_points(rotation, centre, scene.backbone);
  rotate_points(rotation, glm::vec3(0.0f), scene.a1);
  rotate_points(rotation, glm::vec3(0.0f), scene.a3);
}

}  // namespace synopset::renderer
