// Automatic schematic layouts for datasets without layout files (SPEC §2, beyond the paper).
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <glm/glm.hpp>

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

std::int64_t cell_key(std::int64_t x, std::int64_t y) {
  return (x << 32) ^ (y + (std::int64_t(1) << 30));
}

struct Sample {
  glm::vec2 p;
  int strand;
};

/// Samples every strand's polyline at `step` into a hash grid of cell size `cell`.
std::unordered_map<std::int64_t, std::vector<Sample>> sample_grid(const Layout& l, float step, float cell) {
  std::unordered_map<std::int64_t, std::vector<Sample>> grid;
  for (int s = 0; s < int(l.strands.size()); ++s) {
    const auto& pts = l.strands[s].points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const glm::vec2 a(pts[i].p), b(pts[i + 1].p);
      const int n = std::max(1, int(glm::length(b - a) / step));
      for (int j = 0; j <= n; ++j) {
        const glm::vec2 p = glm::mix(a, b, float(j) / float(n));
        const std::int64_t key =
            cell_key(std::int64_t(std::floor(p.x / cell)), std::int64_t(std::floor(p.y / cell)));
        grid[key].push_back({p, s});
      }
    }
  }
  return grid;
}

/// One relaxation step: each control point moves away from other strands' samples closer than `d`.
void push_apart_once(Layout& l, float d) {
  const auto grid = sample_grid(l, d * 0.5f, d);
  for (int s = 0; s < int(l.strands.size()); ++s) {
    auto& pts = l.strands[s].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const glm::vec2 p(pts[i].p);
      // Perpendicular of the strand's local direction: the way out when samples coincide.
      const glm::vec2 dir = glm::vec2(pts[std::min(i + 1, pts.size() - 1)].p - pts[i > 0 ? i - 1 : 0].p);
      const glm::vec2 perp =
          glm::length(dir) > 0.0f ? glm::normalize(glm::vec2(-dir.y, dir.x)) : glm::vec2(0, 1);
      glm::vec2 push(0.0f);
      const std::int64_t cx = std::int64_t(std::floor(p.x / d)), cy = std::int64_t(std::floor(p.y / d));
      for (std::int64_t gx = cx - 1; gx <= cx + 1; ++gx)
        for (std::int64_t gy = cy - 1; gy <= cy + 1; ++gy) {
          auto it = grid.find(cell_key(gx, gy));
          if (it == grid.end()) continue;
          for (const auto& q : it->second) {
            if (q.strand == s) continue;
            const glm::vec2 delta = p - q.p;
            const float dist = glm::length(delta);
            if (dist >= d) continue;
            const glm::vec2 away = dist > 1e-6f ? delta / dist : (s > q.strand ? perp : -perp);
            push += away * (d - dist) * 0.5f;
          }
        }
      const float len = glm::length(push);
      if (len > d * 0.5f) push *= d * 0.5f / len;  // bounded steps keep the relaxation stable
      pts[i].p += glm::vec3(push, 0.0f);
    }
  }
}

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
  float extent = 0.0f;
  for (auto& s : out.strands)
    for (auto& p : s.points) {
      p.p = glm::vec3(glm::vec2(p.p) - centre, 0.0f);
      extent = std::max({extent, std::abs(p.p.x), std::abs(p.p.y)});
    }
  if (extent <= 0.0f) return out;
  for (auto& s : out.strands)
    for (auto& p : s.points) p.p /= extent;
  // Minimum spacing between strands: a fraction of the layout, smaller for many strands.
  const float d =
      std::clamp(0.6f / std::sqrt(float(std::max<std::size_t>(out.strands.size(), 1))), 0.005f, 0.05f);
  for (int iter = 0; iter < 30; ++iter) push_apart_once(out, d);
  return out;
}

}  // namespace synopset::renderer
