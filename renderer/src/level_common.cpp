#include "level_common.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace synopset::renderer::detail {

float plane_depth(const View& view) {
  return std::max(view.depth_of(view.target), view.near_plane * 2.0f);
}

std::vector<int> heatbar_order(const Scene& scene) {
  const int n = int(scene.strands.size());
  std::vector<int> order;
  std::vector<char> used(n, 0);
  for (int s : scene.strand_order)
    if (s >= 0 && s < n && !used[s]) order.push_back(s), used[s] = 1;
  for (int s = 0; s < n; ++s)  // strands the order leaves out follow in topology order
    if (!used[s]) order.push_back(s);
  return order;
}

std::vector<glm::vec3> polyline_points(const StrandLayout& layout, int nucleotides,
                                       const std::function<glm::vec3(glm::vec3)>& map) {
  std::vector<glm::vec3> out;
  const auto& pts = layout.points;
  if (pts.empty() || nucleotides <= 0) return out;
  out.resize(nucleotides);
  std::size_t seg = 0;
  for (int k = 0; k < nucleotides; ++k) {
    while (seg + 1 < pts.size() && pts[seg + 1].k <= k) ++seg;
    glm::vec3 p;
    if (k <= pts.front().k) {
      p = pts.front().p;
    } else if (seg + 1 >= pts.size()) {
      p = pts.back().p;
    } else {
      const auto& a = pts[seg];
      const auto& b = pts[seg + 1];
      const float t = b.k > a.k ? float(k - a.k) / float(b.k - a.k) : 0.0f;
      p = glm::mix(a.p, b.p, t);
    }
    out[k] = map(p);
  }
  return out;
}

void add_heatbar_layer(const Scene& scene, const View& view, const std::vector<StrandChain>& chains,
                       float shade3d, DrawList& out) {
  DrawLayer layer;
  layer.halo_band = kTubeHaloBand;
  float radius_sum = 0.0f;
  for (std::size_t s = 0; s < chains.size(); ++s) {
    if (chains[s].points.empty()) continue;
    std::vector<Rgba8> inside, contour;
    heatbar_colours(scene, int(s), inside, contour);
    ChainSpec spec = chain_spec(chains[s], std::move(inside), std::move(contour), shade3d, 0.0f);
    spec.nucleotides = scene.strands[s].nucleotides;
    append_ballchain(spec, view, layer);
    radius_sum += chains[s].radius;
  }
  const float r = chains.empty() ? 1.0f : radius_sum / float(chains.size());
  layer.halo_depth_threshold = 0.5f * r;
  layer.ao_radius = 2.0f * r;
  out.layers.push_back(std::move(layer));
}

float heatbar_diameter_px(int height) {
  return std::clamp(0.05f * float(height), 4.0f, 48.0f);
}

}  // namespace synopset::renderer::detail

namespace synopset::renderer {

void heatbar_colours(const Scene& scene, int s, std::vector<Rgba8>& inside, std::vector<Rgba8>& contour) {
  const auto& strand = scene.strands[s];
  const Rgba8 id = pack_rgba(strand.colour);
  inside.assign(strand.nucleotides.size(), id);
  contour.resize(strand.nucleotides.size());
  for (std::size_t i = 0; i < strand.nucleotides.size(); ++i) {
    const auto nt = std::size_t(strand.nucleotides[i]);
    contour[i] = pack_rgba(
        status_colour(nt < scene.status.size() ? scene.status[nt] : Status::unbonded, scene.palette));
  }
}

std::array<int, 5> status_counts(const Scene& scene) {
  std::array<int, 5> counts{};
  for (Status s : scene.status) ++counts[std::size_t(s)];
  return counts;
}

std::array<int, 4> bar_columns(const std::array<int, 4>& counts, int width) {
  std::array<int, 4> cols{};
  const int w = std::max(width, 0);
  long total = 0;
  int nonzero = 0;
  for (int k : counts) total += std::max(k, 0), nonzero += k > 0;
  if (total == 0) {
    cols[2] = w;  // nothing to show: the unbonded grey
    return cols;
  }
  const int minimum = w >= 2 * nonzero ? 2 : 0;
  std::array<double, 4> ideal{};
  std::array<bool, 4> pinned{};
  int sum = 0;
  for (int i = 0; i < 4; ++i) {
    ideal[i] = double(std::max(counts[i], 0)) * w / double(total);
    cols[i] = int(std::floor(ideal[i]));
    if (counts[i] > 0 && cols[i] < minimum) cols[i] = minimum, pinned[i] = true;
    sum += cols[i];
  }
  // Largest remainder: give to the part furthest below its ideal, take from the one furthest above.
  while (sum != w) {
    const int step = sum < w ? 1 : -1;
    int best = -1;
    double best_gap = -1e300;
    for (int i = 0; i < 4; ++i) {
      if (counts[i] <= 0 || pinned[i] || (step < 0 && cols[i] <= minimum)) continue;
      const double gap = step * (ideal[i] - cols[i]);
      if (gap > best_gap) best_gap = gap, best = i;
    }
    if (best < 0) break;
    cols[best] += step;
    sum += step;
  }
  return cols;
}

glm::vec4 sequential_edges(const Scene& scene, int length_px) {
  return sequential_edges(status_counts(scene), length_px);
}

glm::vec4 sequential_edges(const std::array<int, 5>& c, int length_px) {
  // Bar order: correct, single, unbonded, incorrect (+ single_bonded).
  const auto cols = bar_columns({c[0], c[3], c[2], c[1] + c[4]}, length_px);
  const float len = float(std::max(length_px, 1));
  const float correct = float(cols[0]) / len, single = float(cols[1]) / len, unbonded = float(cols[2]) / len;
  return glm::vec4(correct, correct + single, correct + single + unbonded, 1.0f);
}

ChainSpec chain_spec(const StrandChain& chain, std::vector<Rgba8> inside, std::vector<Rgba8> contour,
                     float shade3d, float sequential_mix) {
  ChainSpec spec;
  spec.points = chain.points;
  spec.c.resize(chain.points.size());
  for (std::size_t i = 0; i < spec.c.size(); ++i) spec.c[i] = float(i);
  spec.smooth = chain.smooth;
  spec.radius = chain.radius;
  spec.inside = std::move(inside);
  spec.contour = std::move(contour);
  spec.shade3d = shade3d;
  spec.sequential_mix = sequential_mix;
  return spec;
}

}  // namespace synopset::renderer
