// Rigid fits of schematic layouts to the structure (issue 18): rotation only, about the centroids (a 2D
// drawing may be read mirrored when its axes say so).
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "level_common.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/orientation.hpp"

namespace synopset::renderer {
namespace {

/// Corresponding per-nucleotide points of the layout and of the structure.
void pairs_of(const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
              const std::vector<glm::vec3>& structure, std::vector<glm::vec3>& from,
              std::vector<glm::vec3>& to) {
  const auto points = layout_nucleotide_points(layout, strand_nucleotides);
  for (std::size_t s = 0; s < points.size(); ++s)
    for (std::size_t k = 0; k < points[s].size(); ++k) {
      const auto nt = std::size_t(strand_nucleotides[s][k]);
      if (nt >= structure.size()) continue;
      from.push_back(points[s][k]);
      to.push_back(structure[nt]);
    }
}

void normalise2d(Layout& layout) {
  float extent = 0.0f;
  for (const auto& s : layout.strands)
    for (const auto& p : s.points) extent = std::max({extent, std::abs(p.p.x), std::abs(p.p.y)});
  if (extent > 0.0f)
    for (auto& s : layout.strands)
      for (auto& p : s.points) p.p = glm::vec3(glm::vec2(p.p) / extent, p.p.z);
}

/// The best turn of the centred points `from` onto `to` in x, y (from's x mirrored when asked), and
/// how well it fits: |sum f x t, sum f . t| / sqrt(sum |f|^2 sum |t|^2), 1 for a perfect fit.
struct Turn2d {
  float angle_rad = 0.0f;
  double correlation = 0.0;
};
Turn2d best_turn(const std::vector<glm::vec3>& from, const std::vector<glm::vec3>& to, bool mirror) {
  const glm::dvec2 cf(glm::vec2(centroid(from))), ct(glm::vec2(centroid(to)));
  // The angle minimising sum |rot(f) - t|^2 over 2D rotations: atan2(sum f x t, sum f . t).
  double cross = 0.0, dot = 0.0, ff = 0.0, tt = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    glm::dvec2 f = glm::dvec2(glm::vec2(from[i])) - cf;
    const glm::dvec2 t = glm::dvec2(glm::vec2(to[i])) - ct;
    if (mirror) f.x = -f.x;
    cross += f.x * t.y - f.y * t.x;
    dot += glm::dot(f, t);
    ff += glm::dot(f, f);
    tt += glm::dot(t, t);
  }
  const double norm = std::sqrt(ff * tt);
  return {float(std::atan2(cross, dot)), norm > 0.0 ? std::hypot(cross, dot) / norm : 0.0};
}

}  // namespace

std::vector<std::vector<glm::vec3>> layout_nucleotide_points(
    const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides) {
  std::vector<std::vector<glm::vec3>> out(strand_nucleotides.size());
  for (std::size_t s = 0; s < out.size() && s < layout.strands.size(); ++s)
    out[s] = detail::polyline_points(layout.strands[s], int(strand_nucleotides[s].size()),
                                     [](glm::vec3 p) { return p; });
  return out;
}

Layout align_layout3d(const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                      const std::vector<glm::vec3>& structure) {
  std::vector<glm::vec3> from, to;
  pairs_of(layout, strand_nucleotides, structure, from, to);
  if (from.empty()) return layout;
  const glm::mat3 q = kabsch_rotation(from, to);
  const glm::vec3 c = centroid(from);
  Layout out = layout;
  for (auto& s : out.strands)
    for (auto& p : s.points) p.p = q * (p.p - c);
  return out;
}

Layout align_layout2d(const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                      const std::vector<glm::vec3>& structure) {
  std::vector<glm::vec3> from, to;
  pairs_of(layout, strand_nucleotides, structure, from, to);
  if (from.empty()) return layout;
  const Turn2d proper = best_turn(from, to, false), mirrored = best_turn(from, to, true);
  const bool mirror = mirrored.correlation > proper.correlation + kMirrorMargin;
  const glm::vec2 centre(centroid(from));
  const float angle = mirror ? mirrored.angle_rad : proper.angle_rad;
  const float c = std::cos(angle), s = std::sin(angle);
  Layout out = layout;
  for (auto& st : out.strands)
    for (auto& p : st.points) {
      glm::vec2 d = glm::vec2(p.p) - centre;
      if (mirror) d.x = -d.x;
      p.p = glm::vec3(c * d.x - s * d.y, s * d.x + c * d.y, p.p.z);
    }
  normalise2d(out);
  return out;
}

}  // namespace synopset::renderer

namespace synopset::renderer {
namespace {

double orient2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Proper crossing of segments ab and cd (interiors cross; touching or collinear overlap is not one).
bool segments_cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double eps = 1e-12;
  const double o1 = orient2d(a, b, c), o2 = orient2d(a, b, d), o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  return ((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) &&
         ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps));
}

}  // namespace

int count_crossings(const Layout& layout) {
  struct Segment {
    glm::dvec2 a, b;
    std::size_t strand, index;
  };
  std::vector<Segment> segs;
  for (std::size_t s = 0; s < layout.strands.size(); ++s) {
    const auto& pts = layout.strands[s].points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      segs.push_back({glm::dvec2(glm::vec2(pts[i].p)), glm::dvec2(glm::vec2(pts[i + 1].p)), s, i});
  }
  // Sweep over x: only segments whose x ranges overlap are tested.
  std::sort(segs.begin(), segs.end(), [](const Segment& l, const Segment& r) {
    return std::min(l.a.x, l.b.x) < std::min(r.a.x, r.b.x);
  });
  int crossings = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const double hi = std::max(segs[i].a.x, segs[i].b.x);
    for (std::size_t j = i + 1; j < segs.size() && std::min(segs[j].a.x, segs[j].b.x) <= hi; ++j) {
      const bool neighbours = segs[i].strand == segs[j].strand &&
                              (segs[i].index + 1 == segs[j].index || segs[j].index + 1 == segs[i].index);
      if (!neighbours && segments_cross(segs[i].a, segs[i].b, segs[j].a, segs[j].b)) ++crossings;
    }
  }
  return crossings;
}

}  // namespace synopset::renderer
