// Level 7, Atomistic (SPEC §4): van der Waals impostor spheres of every template atom, element colour
// blended with the strand colour, status colour as the halo.
#include "level7_atomistic.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "synopset/renderer/atom_templates.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "transition_levels.hpp"

namespace synopset::renderer {

std::size_t append_atoms(const Scene& scene, const View& view, DrawLayer& layer) {
  const AtomTemplates& templates = atom_templates();
  const std::size_t n = scene.positions.size();
  if (scene.a1.size() != n || scene.a3.size() != n) return 0;
  std::size_t added = 0;
  const float reach = 1.3f;  // every template atom lies within this of r (oxDNA units)
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const SceneStrand& strand = scene.strands[s];
    ChainParams params;
    params.colour_offset = std::uint32_t(layer.inside_colours.size());
    params.shade3d = 1.0f;
    params.halo = 1.0f;
    params.sequential_mix = 0.0f;
    const std::uint32_t chain = std::uint32_t(layer.chains.size());
    layer.colour_nucleotides.resize(layer.inside_colours.size(), -1);
    std::uint32_t colours = 0;
    for (std::int32_t nt : strand.nucleotides) {
      const auto i = std::size_t(nt);
      if (i >= n || !view.sphere_visible(scene.positions[i], reach)) continue;
      const NucleotideAxes axes = nucleotide_axes(scene.a1[i], scene.a3[i]);
      const Base base = i < scene.base.size() ? scene.base[i] : Base::other;
      const Rgba8 status = pack_rgba(
          status_colour(i < scene.status.size() ? scene.status[i] : Status::unbonded, scene.palette));
      for (const TemplateAtom& atom : templates.of(base)) {
        const glm::vec3 p = place_atom(atom, scene.positions[i], axes.a1, axes.a2, axes.a3);
        if (!view.sphere_visible(p, atom.radius)) continue;
        layer.inside_colours.push_back(
            pack_rgba(glm::mix(element_colour(atom.element), strand.colour, kAtomStrandBlend)));
        layer.contour_colours.push_back(status);
        layer.colour_nucleotides.push_back(nt);
        SphereInstance sphere;
        sphere.centre_radius = glm::vec4(p, atom.radius);
        sphere.dc_dworld_c = glm::vec4(0.0f, 0.0f, 0.0f, float(colours));
        sphere.chain = chain;
        layer.spheres.push_back(sphere);
        ++colours;
        ++added;
      }
    }
    if (colours == 0) {
      layer.inside_colours.push_back(0xffffffffu);
      layer.contour_colours.push_back(0xffffffffu);
      layer.colour_nucleotides.push_back(-1);
      colours = 1;
    }
    params.colour_count = colours;
    params.c_min = 0.0f;
    params.c_max = float(colours - 1);
    layer.chains.push_back(params);
  }
  return added;
}

namespace {

class Atomistic final : public Representation {
 public:
  const char* name() const override { return "atomistic"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    DrawLayer layer;
    layer.halo_band = 0.3f;  // a ring on every atom
    layer.halo_depth_threshold = 0.6f;
    layer.ao_radius = 0.6f;
    append_atoms(scene, view, layer);
    out.layers.push_back(std::move(layer));
  }
};

}  // namespace

const Representation& detail::atomistic_representation() {
  static const Atomistic rep;
  return rep;
}

}  // namespace synopset::renderer
