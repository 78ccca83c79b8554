// Level 2, Heatbar Array (SPEC §4): one straight bar per strand in a 2D grid, in the user's order.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "level_common.hpp"
#include "levels.hpp"

namespace synopset::renderer {
namespace {

/// Bars flow left to right into rows of width `row_width` (pixels); returns each bar's row and x.
struct Flow {
  std::vector<int> row;
  std::vector<float> x;
  int rows = 0;
  std::vector<float> row_width;
};

float bar_length_px(int nucleotides, float q, float d) {
  return float(std::max(nucleotides - 1, 0)) * q + d;
}

Flow flow(const std::vector<int>& lengths, float q, float d, float row_width) {
  Flow f;
  f.row.resize(lengths.size());
  f.x.resize(lengths.size());
  const float gap = 0.8f * d;
  float x = 0.0f;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    const float len = bar_length_px(lengths[i], q, d);
    if (f.rows == 0 || (x > 0.0f && x + len > row_width)) {
      f.row_width.push_back(0.0f);
      ++f.rows;
      x = 0.0f;
    }
    f.row[i] = f.rows - 1;
    f.x[i] = x;
    f.row_width.back() = x + len;
    x += len + gap;
  }
  return f;
}

}  // namespace

std::vector<StrandChain> heatbar_chains(const Scene& scene, const View& view) {
  const auto order = detail::heatbar_order(scene);
  std::vector<int> lengths;
  int longest = 1;
  for (int s : order) {
    lengths.push_back(int(scene.strands[s].nucleotides.size()));
    longest = std::max(longest, lengths.back());
  }
  const float margin = 0.06f * float(std::min(view.width, view.height));
  const float avail_w = std::max(float(view.width) - 2.0f * margin, 8.0f);
  const float avail_h = std::max(float(view.height) - 2.0f * margin, 8.0f);
  // Largest bar thickness and nucleotide pitch that fit: thinner bars only when rows run out.
  float d = detail::heatbar_diameter_px(view.height), q = 0.0f;
  Flow f;
  for (;; d *= 0.85f) {
    float lo = 0.0f, hi = std::max((avail_w - d) / float(std::max(longest - 1, 1)), 0.0f);
    for (int it = 0; it < 40; ++it) {
      const float mid = 0.5f * (lo + hi);
      if (float(flow(lengths, mid, d, avail_w).rows) * 1.8f * d <= avail_h)
        lo = mid;
      else
        hi = mid;
    }
    q = lo;
    f = flow(lengths, q, d, avail_w);
    if ((q >= 1.0f && float(f.rows) * 1.8f * d <= avail_h) || d < 1.5f) break;
  }
  const float depth = detail::plane_depth(view);
  const float px = view.world_per_pixel(depth);
  const float pitch = 1.8f * d;
  const float top = 0.5f * (float(view.height) + float(f.rows) * pitch) - 0.5f * pitch;
  float widest = 0.0f;
  for (float w : f.row_width) widest = std::max(widest, w);
  const float left = 0.5f * (float(view.width) - widest);
  std::vector<StrandChain> chains(scene.strands.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    StrandChain& c = chains[order[i]];
    c.radius = 0.5f * d * px;
    c.points.resize(lengths[i]);
    const float y = top - float(f.row[i]) * pitch;
    for (int k = 0; k < lengths[i]; ++k)
      c.points[k] = view.unproject(glm::vec2(left + f.x[i] + 0.5f * d + float(k) * q, y), depth);
  }
  return chains;
}

namespace {

class HeatbarArray final : public Representation {
 public:
  const char* name() const override { return "heatbar-array"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    detail::add_heatbar_layer(scene, view, heatbar_chains(scene, view), 1.0f, out);
  }
};

}  // namespace

const Representation& detail::heatbar_array_representation() {
  static const HeatbarArray rep;
  return rep;
}

}  // namespace synopset::renderer
