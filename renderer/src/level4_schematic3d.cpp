// Level 4, Schematic-3D (SPEC §4): heatbar tubes along the 3D target layout (world units), sharp
// bends at the layout points, seen through the orbit camera.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "level_common.hpp"
#include "levels.hpp"

namespace synopset::renderer {
namespace {

float median_pitch(const std::vector<StrandChain>& chains) {
  std::vector<float> pitches;
  for (const auto& c : chains)
    for (std::size_t i = 0; i + 1 < c.points.size(); i += std::max<std::size_t>(1, c.points.size() / 16))
      pitches.push_back(glm::length(c.points[i + 1] - c.points[i]));
  std::erase_if(pitches, [](float p) { return p <= 1e-6f; });
  if (pitches.empty()) return 0.4f;
  std::nth_element(pitches.begin(), pitches.begin() + pitches.size() / 2, pitches.end());
  return pitches[pitches.size() / 2];
}

float structure_radius(const Scene& scene) {
  return scene.structure_radius > 0.0f ? scene.structure_radius
                                       : std::max(bounding_radius(scene.positions), 1.0f);
}

}  // namespace

std::vector<StrandChain> schematic3d_chains(const Scene& scene, const View& view) {
  Layout layout = scene.layout3d;
  if (layout.empty() && !scene.layout2d.empty())
    layout = layout3d_to_world(scene.layout2d, structure_radius(scene));
  std::vector<StrandChain> chains(scene.strands.size());
  std::vector<StrandChain> fallback;
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const int n = int(scene.strands[s].nucleotides.size());
    if (s < layout.strands.size())
      chains[s].points = detail::polyline_points(layout.strands[s], n, [](glm::vec3 p) { return p; });
    if (chains[s].points.empty() && n > 0) {  // no layout for this strand: its heatbar place
      if (fallback.empty())
        fallback =
            heatbar_chains(scene, make_view(front_camera(structure_radius(scene), view.width, view.height),
                                            view.width, view.height, structure_radius(scene)));
      chains[s].points = fallback[s].points;
    }
  }
  const float radius = std::clamp(1.4f * median_pitch(chains), 0.05f, 4.0f);
  for (auto& c : chains) c.radius = radius;
  return chains;
}

namespace {

class Schematic3d final : public Representation {
 public:
  const char* name() const override { return "schematic-3d"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    detail::add_heatbar_layer(scene, view, schematic3d_chains(scene, view), 1.0f, out);
  }
};

}  // namespace

const Representation& detail::schematic3d_representation() {
  static const Schematic3d rep;
  return rep;
}

}  // namespace synopset::renderer
