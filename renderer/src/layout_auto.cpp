// Automatic schematic layouts for datasets without layout files (SPEC §2, beyond the paper).
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "layout_lanes.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/orientation.hpp"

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

/// Designed partners farther apart than this are not paired in the structure: their midpoint is no
/// point of a duplex axis (world units; a formed pair's centres are about 1.2 apart).
constexpr float kMaxPairDistance = 2.0f;

/// The duplex axis under each nucleotide of a strand: the midpoint of it and its designed partner
/// where that pair is formed in the structure, else the nucleotide itself (single-stranded parts).
std::vector<glm::vec3> pair_axis_path(const std::vector<std::int32_t>& nts, const std::vector<glm::vec3>& pos,
                                      const std::vector<std::int32_t>& partner) {
  std::vector<glm::vec3> out(nts.size());
  for (std::size_t i = 0; i < nts.size(); ++i) {
    const glm::vec3 p = pos[nts[i]];
    const std::int32_t q = std::size_t(nts[i]) < partner.size() ? partner[nts[i]] : -1;
    const bool formed = q >= 0 && std::size_t(q) < pos.size() && glm::distance(p, pos[q]) < kMaxPairDistance;
    out[i] = formed ? 0.5f * (p + pos[q]) : p;
  }
  return out;
}

/// Consecutive axis points farther apart than this sit on different helices: the strand crosses over
/// there (world units; neighbouring base pairs are 0.39 apart along an axis, helices about 2.5).
constexpr float kCrossoverJump = 1.2f;

/// A stretch of a strand between crossovers, as indices into its axis path (inclusive).
struct Run {
  int first = 0, last = 0;
};

/// The stretches of an axis path between crossovers, in order.
std::vector<Run> helix_runs(const std::vector<glm::vec3>& axis) {
  std::vector<Run> runs{{0, 0}};
  for (int i = 1; i < int(axis.size()); ++i) {
    if (glm::distance(axis[i - 1], axis[i]) > kCrossoverJump) runs.push_back({i, i});
    runs.back().last = i;
  }
  return runs;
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
                     const std::vector<glm::vec3>& design_positions, const std::vector<std::int32_t>& partner,
                     float tolerance) {
  const glm::vec3 centre = centroid(design_positions);
  Layout out;
  out.strands.resize(strand_nucleotides.size());
  for (std::size_t s = 0; s < strand_nucleotides.size(); ++s) {
    const auto& nts = strand_nucleotides[s];
    if (nts.empty()) continue;
    const bool paired = !partner.empty();
    const auto path =
        paired ? pair_axis_path(nts, design_positions, partner) : axis_path(nts, design_positions);
    std::vector<int> keep;
    const auto runs = paired ? helix_runs(path) : std::vector<Run>{{0, int(path.size()) - 1}};
    for (const Run& r : runs) {
      // Each run between crossovers is simplified alone: its ends, the crossover corners, always stay.
      keep.push_back(r.first);
      douglas_peucker(path, r.first, r.last, tolerance, keep);
      if (r.last > r.first) keep.push_back(r.last);
    }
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

Layout generated_layout2d(const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                          const std::vector<glm::vec3>& design_positions,
                          const std::vector<std::int32_t>& partner) {
  Layout u = auto_layout2d(auto_layout3d(strand_nucleotides, design_positions, partner));
  if (partner.empty()) return u;
  const int u_crossings = count_crossings(u);
  if (u_crossings == 0) return u;
  Layout v = auto_layout2d(auto_layout3d(strand_nucleotides, design_positions));
  return count_crossings(v) < u_crossings ? v : u;
}

}  // namespace synopset::renderer
