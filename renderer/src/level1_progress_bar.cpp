// Level 1, Progress Bar (SPEC §4): one flat bar, coloured sequentially by the status fractions; with a
// selection (issue 22) a second bar of the selected nucleotides below it.
#include <algorithm>

#include <glm/glm.hpp>

#include "emphasis.hpp"
#include "level_common.hpp"
#include "levels.hpp"

namespace synopset::renderer {

int progress_bar_length_px(const View& view) {
  return std::max(1, int(std::lround(0.84f * float(view.width))));
}

float progress_bar_diameter_px(int height) {
  return std::clamp(0.07f * float(height), 6.0f, 80.0f);
}

StrandChain progress_bar_chain(const Scene& scene, const View& view, float offset_diameters) {
  std::size_t total = 0;
  for (const auto& s : scene.strands) total += s.nucleotides.size();
  StrandChain chain;
  const float depth = detail::plane_depth(view);
  const float px = view.world_per_pixel(depth);
  const float diameter_px = progress_bar_diameter_px(view.height);
  const int length_px = progress_bar_length_px(view);
  chain.radius = 0.5f * diameter_px * px;
  chain.smooth = false;
  // Square ends on pixel boundaries: the centre line is the whole bar, each colour part whole columns.
  const float x0 = float((view.width - length_px) / 2);
  const float x1 = x0 + float(length_px);
  const float y = 0.5f * float(view.height) + offset_diameters * diameter_px;
  const std::size_t n = std::max<std::size_t>(total, 1);
  chain.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float t = n > 1 ? float(i) / float(n - 1) : 0.5f;
    chain.points[i] = view.unproject(glm::vec2(glm::mix(x0, x1, t), y), depth);
  }
  return chain;
}

namespace {

/// One flat bar of the sequential scheme for status `counts`; the parts of statuses outside the status
/// filter are faded.
DrawLayer bar_layer(const Scene& scene, const View& view, const StrandChain& chain,
                    const std::array<int, 5>& counts) {
  DrawLayer layer;
  layer.sequential_edges = sequential_edges(counts, progress_bar_length_px(view));
  layer.sequential_colours = sequential_colours(scene.palette);
  // Bar order: correct, single, unbonded, incorrect (with single_bonded).
  constexpr Status kParts[4] = {Status::correct, Status::single, Status::unbonded, Status::incorrect};
  for (int k = 0; k < 4; ++k)
    if (!detail::status_shown(scene, kParts[k]))
      layer.sequential_colours[k] = faded_colour(layer.sequential_colours[k], scene.background);
  layer.ao_radius = chain.radius;
  ChainSpec spec = chain_spec(chain, {}, {}, /*shade3d=*/0.0f, /*sequential_mix=*/1.0f);
  spec.halo = 0.0f;
  spec.depth_scale = 0.02f;  // flat: a 2D bar whose outline and colour edges are exact in pixels
  spec.square_ends = true;   // no round cap hides the first or last columns
  append_ballchain(spec, view, layer);
  return layer;
}

class ProgressBar final : public Representation {
 public:
  const char* name() const override { return "progress-bar"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    out.layers.push_back(bar_layer(scene, view, progress_bar_chain(scene, view), status_counts(scene)));
    detail::append_selection_bar(scene, view, 1.0f, out);
  }
};

}  // namespace

void detail::append_selection_bar(const Scene& scene, const View& view, float opacity, DrawList& out) {
  if (opacity <= 0.0f || !has_selection(scene)) return;
  const StrandChain chain = progress_bar_chain(scene, view, kSelectionBarOffset);
  out.layers.push_back(bar_layer(scene, view, chain, selected_status_counts(scene)));
  out.layers.back().opacity = opacity;
}

const Representation& detail::progress_bar_representation() {
  static const ProgressBar rep;
  return rep;
}

}  // namespace synopset::renderer
