// Level 3, Schematic-2D (SPEC §4): heatbars bent along the 2D layout. Each layout point is fitted
// into the viewport in pixels, then inverse-projected onto the target plane, so the perspective
// camera puts it back on exactly that pixel.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "level_common.hpp"
#include "levels.hpp"

namespace synopset::renderer {
namespace {

/// Median pixel length per nucleotide step over the strands' polylines.
float median_pitch_px(const Layout& layout, const Fit2d& fit, const Scene& scene) {
  std::vector<float> pitches;
  for (std::size_t s = 0; s < layout.strands.size() && s < scene.strands.size(); ++s) {
    const auto& pts = layout.strands[s].points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const int dk = pts[i + 1].k - pts[i].k;
      if (dk <= 0) continue;
      const float len =
          glm::length(fit.to_pixels(glm::vec2(pts[i + 1].p)) - fit.to_pixels(glm::vec2(pts[i].p)));
      pitches.push_back(len / float(dk));
    }
  }
  if (pitches.empty()) return 4.0f;
  std::nth_element(pitches.begin(), pitches.begin() + pitches.size() / 2, pitches.end());
  return pitches[pitches.size() / 2];
}

}  // namespace

std::vector<StrandChain> schematic2d_chains(const Scene& scene, const View& view) {
  const Layout& layout = scene.layout2d;
  if (layout.empty()) return heatbar_chains(scene, view);
  const Fit2d fit = fit_layout2d(layout, view.width, view.height);
  const float depth = detail::plane_depth(view);
  const float px = view.world_per_pixel(depth);
  const float d =
      std::clamp(2.6f * median_pitch_px(layout, fit, scene), 2.0f, detail::heatbar_diameter_px(view.height));
  std::vector<StrandChain> chains(scene.strands.size());
  std::vector<StrandChain> fallback;
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const int n = int(scene.strands[s].nucleotides.size());
    StrandChain& c = chains[s];
    c.radius = 0.5f * d * px;
    if (s < layout.strands.size())
      c.points = detail::polyline_points(layout.strands[s], n, [&](glm::vec3 p) {
        return view.unproject(fit.to_pixels(glm::vec2(p)), depth);
      });
    if (c.points.empty() && n > 0) {  // the layout leaves this strand out: keep its heatbar place
      if (fallback.empty()) fallback = heatbar_chains(scene, view);
      c.points = fallback[s].points;
    }
  }
  return chains;
}

namespace {

class Schematic2d final : public Representation {
 public:
  const char* name() const override { return "schematic-2d"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    detail::add_heatbar_layer(scene, view, schematic2d_chains(scene, view), 1.0f, out);
  }
};

}  // namespace

const Representation& detail::schematic2d_representation() {
  static const Schematic2d rep;
  return rep;
}

}  // namespace synopset::renderer
