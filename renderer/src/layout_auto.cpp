// Automatic schematic layouts for datasets without layout files (SPEC §2, beyond the paper).
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "layout_lanes.hpp"
#include "synopset/renderer/layout.hpp"

namespace synopset::renderer {
namespace {

/// Moving average over about one helical turn (10.5 bp), clipped at the strand's ends: the mean of a
/// helix's points over a turn lies on its axis.
std::vector<glm::vec3> axis_path(const std::vector<std::int32_t>& nts, const std::vector<glm::vec3>& pos) {
  const int n = int(nts.size()), half = 5;
  std::vector<glm::vec3> out(n);
  for (int i = 0; i < n; ++i) {
    glm::vec3 sum(0.0f);
    int lo = std::max(0, i - half), hi = std::min(n - 1, i + half);
    for (int j = lo; j <= hi; ++j) sum += pos[nts[j]];
    out[i] = sum / float(hi - lo + 1);
  }
  return out;
}

float point_segment_distance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

void douglas_peucker(const std::vector<glm::vec3>& p, int first, int last, float tol,
                     std::vector<int>& keep) {
  float worst = -1.0f;
  int at = -1;
  for (int i = first + 1; i < last; ++i) {
    const float d = point_segment_distance(p[i], p[first], p[last]);
    if (d > worst) worst = d, at = i;
  }
  if (at < 0 || worst <= tol) return;
  douglas_peucker(p, first, at, tol, keep);
  keep.push_back(at);
  douglas_peucker(p, at, last, tol, keep);
}

/// Sideways distance between the lanes of strands that share a helix in generated 2D layouts (world
/// units, before normalisation; a duplex is about 2 wide, helices about 2.5 apart).
constexpr float kLaneWidth = 0.45f;

}  // namespace

Layout auto_layout3d(const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                     const std::vector<glm::vec3>& design_positions, float tolerance) {
  glm::dvec3 sum(0.0);
  for (const auto& p : design_positions) sum += glm::dvec3(p);
  const glm::vec3 centre =
      design_positions.empty() ? glm::vec3(0.0f) : glm::vec3(sum / double(design_positions.size()));
  Layout out;
  out.strands.resize(strand_nucleotides.size());
  for (std::size_t s = 0; s < strand_nucleotides.size(); ++s) {
    const auto& nts = strand_nucleotides[s];
    if (nts.empty()) continue;
    const auto path = axis_path(nts, design_positions);
    std::vector<int> keep{0};
    douglas_peucker(path, 0, int(path.size()) - 1, tolerance, keep);
    if (path.size() > 1) keep.push_back(int(path.size()) - 1);
    std::sort(keep.begin(), keep.end());
    for (int k : keep) out.strands[s].points.push_back({k, path[k] - centre});
  }
  return out;
}

Layout auto_layout2d(const Layout& layout3d) {
  glm::dvec2 mean(0.0);
  std::size_t count = 0;
  for (const auto& s : layout3d.strands)
    for (const auto& p : s.points) mean += glm::dvec2(p.p), ++count;
  Layout out = layout3d;
  if (count == 0) return out;
  const glm::vec2 centre(mean / double(count));
  // The front camera's view of the 3D layout: in the principal frame its x, y are the best-fit plane.
  for (auto& s : out.strands)
    for (auto& p : s.points) p.p = glm::vec3(glm::vec2(p.p) - centre, 0.0f);
  detail::assign_lanes(out, kLaneWidth);
  detail::retract_crossing_ends(out);
  float extent = 0.0f;
  for (const auto& s : out.strands)
    for (const auto& p : s.points) extent = std::max({extent, std::abs(p.p.x), std::abs(p.p.y)});
  if (extent <= 0.0f) return out;
  for (auto& s : out.strands)
    for (auto& p : s.points) p.p /= extent;
  return out;
}

}  // namespace synopset::renderer
