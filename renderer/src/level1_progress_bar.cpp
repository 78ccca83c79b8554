// Level 1, Progress Bar (SPEC §4): one flat bar, coloured sequentially by the status fractions.
#include <algorithm>

#include <glm/glm.hpp>

#include "level_common.hpp"
#include "levels.hpp"

namespace synopset::renderer {

int progress_bar_length_px(const View& view) {
  return std::max(1, int(std::lround(0.84f * float(view.width))));
}

StrandChain progress_bar_chain(const Scene& scene, const View& view) {
  std::size_t total = 0;
  for (const auto& s : scene.strands) total += s.nucleotides.size();
  StrandChain chain;
  const float depth = detail::plane_depth(view);
  const float px = view.world_per_pixel(depth);
  const float diameter_px = std::clamp(0.07f * float(view.height), 6.0f, 80.0f);
  const int length_px = progress_bar_length_px(view);
  chain.radius = 0.5f * diameter_px * px;
  chain.smooth = false;
  // Square ends on pixel boundaries: the centre line is the whole bar, each colour part whole columns.
  const float x0 = float((view.width - length_px) / 2);
  const float x1 = x0 + float(length_px);
  const float y = 0.5f * float(view.height);
  const std::size_t n = std::max<std::size_t>(total, 1);
  chain.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float t = n > 1 ? float(i) / float(n - 1) : 0.5f;
    chain.points[i] = view.unproject(glm::vec2(glm::mix(x0, x1, t), y), depth);
  }
  return chain;
}

namespace {

class ProgressBar final : public Representation {
 public:
  const char* name() const override { return "progress-bar"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    const StrandChain chain = progress_bar_chain(scene, view);
    DrawLayer layer;
    layer.sequential_edges = sequential_edges(scene, progress_bar_length_px(view));
    layer.sequential_colours = sequential_colours(scene.palette);
    layer.ao_radius = chain.radius;
    ChainSpec spec = chain_spec(chain, {}, {}, /*shade3d=*/0.0f, /*sequential_mix=*/1.0f);
    spec.halo = 0.0f;
    spec.depth_scale = 0.02f;  // flat: a 2D bar whose outline and colour edges are exact in pixels
    spec.square_ends = true;   // no round cap hides the first or last columns
    append_ballchain(spec, view, layer);
    out.layers.push_back(std::move(layer));
  }
};

}  // namespace

const Representation& detail::progress_bar_representation() {
  static const ProgressBar rep;
  return rep;
}

}  // namespace synopset::renderer
