#include "layout_lanes.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace synopset::renderer::detail {
namespace {

struct Segment {
  std::size_t strand = 0, index = 0;  ///< control points index, index + 1 of the strand
  glm::vec2 a{0.0f}, b{0.0f}, u{1.0f, 0.0f}, n{0.0f, 1.0f};
  float length = 0.0f;
  int side = 0;  ///< preferred side along n: -1, 0, +1
  int lane = 0;
};

glm::vec2 xy(const LayoutPoint& p) {
  return glm::vec2(p.p);
}

std::vector<Segment> segments_of(const Layout& layout) {
  std::vector<Segment> out;
  for (std::size_t s = 0; s < layout.strands.size(); ++s) {
    const auto& pts = layout.strands[s].points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Segment g;
      g.strand = s, g.index = i, g.a = xy(pts[i]), g.b = xy(pts[i + 1]);
      g.length = glm::length(g.b - g.a);
      if (g.length <= 1e-6f) continue;
      g.u = (g.b - g.a) / g.length;
      g.n = {-g.u.y, g.u.x};
      // The side the strand leaves towards at both ends of this segment.
      glm::vec2 away(0.0f);
      if (i > 0 && glm::length(xy(pts[i - 1]) - g.a) > 1e-6f) away += glm::normalize(xy(pts[i - 1]) - g.a);
      if (i + 2 < pts.size() && glm::length(xy(pts[i + 2]) - g.b) > 1e-6f)
        away += glm::normalize(xy(pts[i + 2]) - g.b);
      const float s_away = glm::dot(away, g.n);
      g.side = s_away > 0.3f ? 1 : s_away < -0.3f ? -1 : 0;
      out.push_back(g);
    }
  }
  return out;
}

/// Whether two segments run along one another: parallel, within `reach` sideways, overlapping along.
bool alongside(const Segment& p, const Segment& q, float reach) {
  if (p.strand == q.strand && (p.index + 1 == q.index || q.index + 1 == p.index)) return false;
  if (std::abs(glm::dot(p.u, q.u)) < 0.96f) return false;
  const glm::vec2 mid = 0.5f * (q.a + q.b);
  if (std::abs(glm::dot(mid - p.a, p.n)) > reach) return false;
  const float qa = glm::dot(q.a - p.a, p.u), qb = glm::dot(q.b - p.a, p.u);
  const float overlap = std::min(p.length, std::max(qa, qb)) - std::max(0.0f, std::min(qa, qb));
  return overlap > 0.05f * std::min(p.length, q.length);
}

/// Lanes to try, nearest the axis first on the preferred side.
std::vector<int> lane_candidates(int side) {
  std::vector<int> out;
  if (side == 0) out.push_back(0);
  for (int k = 1; k <= 8; ++k) {
    if (side >= 0) out.push_back(k);
    if (side <= 0) out.push_back(-k);
  }
  if (side != 0) out.push_back(0);
  for (int k = 1; k <= 8; ++k) out.push_back(-side * k);
  return out;
}

void choose_lanes(std::vector<Segment>& segs, float lane_width) {
  std::vector<std::size_t> order(segs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t l, std::size_t r) { return segs[l].length > segs[r].length; });
  const float reach = 2.5f * lane_width;
  std::vector<std::size_t> placed;
  for (std::size_t i : order) {
    Segment& g = segs[i];
    std::vector<float> taken;  // lane positions of placed neighbours, measured along g.n
    for (std::size_t j : placed) {
      const Segment& h = segs[j];
      if (!alongside(g, h, reach) && !alongside(h, g, reach)) continue;
      taken.push_back(glm::dot(h.a - g.a, g.n) + float(h.lane) * lane_width * glm::dot(h.n, g.n));
    }
    for (int lane : lane_candidates(g.side)) {
      const bool free = std::none_of(taken.begin(), taken.end(), [&](float t) {
        return std::abs(float(lane) * lane_width - t) < 0.9f * lane_width;
      });
      if (free) {
        g.lane = lane;
        break;
      }
    }
    placed.push_back(i);
  }
}

/// Where the lines p + s u and q + t v meet; `fallback` when they are (nearly) parallel.
glm::vec2 meet(glm::vec2 p, glm::vec2 u, glm::vec2 q, glm::vec2 v, glm::vec2 fallback) {
  const float den = u.x * v.y - u.y * v.x;
  if (std::abs(den) < 0.2f) return fallback;
  const glm::vec2 d = q - p;
  const float s = (d.x * v.y - d.y * v.x) / den;
  return p + s * u;
}

/// Parameter along ab where it crosses cd properly, or -1.
float crossing_at(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d) {
  const glm::vec2 r = b - a, s = d - c;
  const float den = r.x * s.y - r.y * s.x;
  if (std::abs(den) < 1e-12f) return -1.0f;
  const glm::vec2 ac = c - a;
  const float t = (ac.x * s.y - ac.y * s.x) / den, w = (ac.x * r.y - ac.y * r.x) / den;
  return t > 1e-6f && t < 1.0f - 1e-6f && w > 1e-6f && w < 1.0f - 1e-6f ? t : -1.0f;
}

}  // namespace

void assign_lanes(Layout& layout, float lane_width) {
  auto segs = segments_of(layout);
  choose_lanes(segs, lane_width);
  // Per strand, the moved line of each segment; corners where consecutive moved lines meet.
  std::vector<std::vector<const Segment*>> by_strand(layout.strands.size());
  for (auto& s : layout.strands) (void)s;
  for (const Segment& g : segs) {
    auto& v = by_strand[g.strand];
    if (v.size() <= g.index) v.resize(g.index + 1, nullptr);
    v[g.index] = &g;
  }
  for (std::size_t s = 0; s < layout.strands.size(); ++s) {
    auto& pts = layout.strands[s].points;
    const auto& lines = by_strand[s];
    std::vector<glm::vec2> moved(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Segment* before = i > 0 && i - 1 < lines.size() ? lines[i - 1] : nullptr;
      const Segment* after = i < lines.size() ? lines[i] : nullptr;
      const glm::vec2 p = xy(pts[i]);
      const glm::vec2 off_b = before ? float(before->lane) * lane_width * before->n : glm::vec2(0.0f);
      const glm::vec2 off_a = after ? float(after->lane) * lane_width * after->n : glm::vec2(0.0f);
      if (before && after)
        moved[i] = meet(p + off_b, before->u, p + off_a, after->u, p + 0.5f * (off_a + off_b));
      else
        moved[i] = p + off_a + off_b;
    }
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i].p = glm::vec3(moved[i], pts[i].p.z);
  }
}

void retract_crossing_ends(Layout& layout) {
  auto segs = segments_of(layout);
  for (std::size_t s = 0; s < layout.strands.size(); ++s) {
    auto& pts = layout.strands[s].points;
    if (pts.size() < 2) continue;
    for (int end = 0; end < 2; ++end) {
      // The end point and its neighbour on the strand: the end slides towards the neighbour.
      const std::size_t e = end == 0 ? 0 : pts.size() - 1, nb = end == 0 ? 1 : pts.size() - 2;
      const std::size_t own = end == 0 ? 0 : pts.size() - 2;  // index of the end segment
      const glm::vec2 from = xy(pts[nb]), to = xy(pts[e]);
      float keep = 1.0f;  // fraction of the segment from the neighbour that stays
      for (const Segment& g : segs) {
        if (g.strand == s && (g.index == own || g.index + 1 == own || own + 1 == g.index)) continue;
        const float t = crossing_at(from, to, g.a, g.b);
        if (t > 0.0f) keep = std::min(keep, 0.9f * t);
      }
      if (keep < 1.0f) pts[e].p = glm::vec3(from + keep * (to - from), pts[e].p.z);
    }
  }
}

}  // namespace synopset::renderer::detail
