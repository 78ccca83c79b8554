// Level 6, All-NT (SPEC §4): per nucleotide a backbone sphere (strand colour), sticks along the
// backbone, a base ellipsoid oriented by a1/a3 and a stick to it (status colour; the base type colour
// close to the camera). Instanced unit meshes.
#include "level6_all_nt.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "level5_precise_snakes.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "transition_levels.hpp"

namespace synopset::renderer {
namespace {

// Unit sphere -> ellipsoid with semi-axes s along the orthonormal axes x, y, z, centred at c.
glm::mat4 ellipsoid(glm::vec3 c, glm::vec3 x, glm::vec3 y, glm::vec3 z, glm::vec3 s) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x * s.x, 0.0f);
  m[1] = glm::vec4(y * s.y, 0.0f);
  m[2] = glm::vec4(z * s.z, 0.0f);
  m[3] = glm::vec4(c, 1.0f);
  return m;
}

// Unit cylinder (radius 1, z in [0, 1]) -> stick of `radius` from a to b.
glm::mat4 stick(glm::vec3 a, glm::vec3 b, float radius) {
  const glm::vec3 d = b - a;
  const float len = glm::length(d);
  const glm::vec3 z = len > 1e-8f ? d / len : glm::vec3(0, 0, 1);
  const glm::vec3 helper = std::abs(z.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 x = glm::normalize(glm::cross(helper, z));
  const glm::vec3 y = glm::cross(z, x);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x * radius, 0.0f);
  m[1] = glm::vec4(y * radius, 0.0f);
  m[2] = glm::vec4(d, 0.0f);
  m[3] = glm::vec4(a, 1.0f);
  return m;
}

glm::vec3 orthonormal_a1(glm::vec3 a1, glm::vec3 a3) {
  const float l = glm::length(a1);
  return l > 1e-8f ? a1 / l : glm::normalize(glm::cross(a3, glm::vec3(0.3f, 0.5f, 0.8f)));
}

MeshInstance instance(const glm::mat4& m, Rgba8 colour) {
  MeshInstance inst;
  inst.model = m;
  inst.colour = colour;
  inst.contour = colour;
  inst.halo = 0.0f;
  return inst;
}

}  // namespace

AllNtCounts append_all_nt(const Scene& scene, const View& view, float growth, DrawLayer& layer,
                          const AllNtStyle& style) {
  AllNtCounts counts;
  const std::size_t n = scene.positions.size();
  const bool oriented = scene.a1.size() == n && scene.a3.size() == n;
  const std::vector<glm::vec3> bb = backbone_sites(scene);
  const float g = std::clamp(growth, 0.0f, 1.0f);
  MeshBatch spheres, sticks;
  spheres.kind = MeshKind::sphere;
  sticks.kind = MeshKind::cylinder;
  const float max2 = kSnakeBreakDistance * kSnakeBreakDistance;
  const float near2 = style.base_colour_distance * style.base_colour_distance;
  // Level of detail per nucleotide: an ellipsoid only a few pixels across (at the internal resolution
  // of the quality preset) looks the same with the coarse unit meshes at a fraction of the triangles;
  // the nucleotide's sticks follow its ellipsoid.
  const float semi_px_world = g * style.base_semi_axes.x * quality_settings(scene.quality).resolution_scale;
  bool all_tiny = oriented;
  auto fine_at = [&](glm::vec3 p) -> std::uint8_t {
    const float world_per_px = view.world_per_pixel(std::max(view.depth_of(p), view.near_plane));
    all_tiny = all_tiny && semi_px_world < style.tiny_below_px * world_per_px;
    return oriented && semi_px_world >= style.coarse_below_px * world_per_px;
  };
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    const SceneStrand& strand = scene.strands[s];
    const Rgba8 strand_colour = pack_rgba(strand.colour);
    // Backbone spheres are impostors (one chain per strand, one colour): exact spheres at a fraction of
    // the triangles a mesh costs llvmpipe.
    // Each sphere has its own colour entry (all the strand colour), so that the entry names its nucleotide.
    ChainParams chain;
    layer.colour_nucleotides.resize(layer.inside_colours.size(), -1);
    chain.colour_offset = std::uint32_t(layer.inside_colours.size());
    chain.shade3d = 1.0f;
    chain.halo = 0.0f;
    const std::uint32_t chain_id = std::uint32_t(layer.chains.size());
    std::uint32_t entries = 0;
    for (std::size_t j = 0; j < strand.nucleotides.size(); ++j) {
      const auto i = std::size_t(strand.nucleotides[j]);
      if (i >= n) continue;
      const glm::vec3 b = bb[i];
      const std::uint8_t fine = fine_at(b);
      if (j + 1 < strand.nucleotides.size() || strand.circular) {
        const auto k = std::size_t(strand.nucleotides[(j + 1) % strand.nucleotides.size()]);
        const glm::vec3 d = k < n ? bb[k] - b : glm::vec3(1e9f);
        if (k < n && k != i && glm::dot(d, d) <= max2 &&
            view.sphere_visible(b + 0.5f * d, 0.5f * glm::length(d))) {
          sticks.instances.push_back(instance(stick(b, bb[k], style.backbone_stick_radius), strand_colour));
          sticks.nucleotides.push_back(std::int32_t(i));
          sticks.fine.push_back(fine);
          ++counts.backbone_sticks;
        }
      }
      if (!view.sphere_visible(b, style.base_offset + 1.0f)) continue;
      SphereInstance sphere;
      sphere.centre_radius = glm::vec4(b, style.backbone_radius);
      sphere.dc_dworld_c.w = float(entries++);
      sphere.chain = chain_id;
      layer.spheres.push_back(sphere);
      layer.inside_colours.push_back(strand_colour);
      layer.contour_colours.push_back(strand_colour);
      layer.colour_nucleotides.push_back(std::int32_t(i));
      ++counts.backbone_spheres;
      if (!oriented || g <= 0.0f) continue;
      const glm::vec3 a3 = glm::normalize(scene.a3[i]);
      const glm::vec3 a1 = orthonormal_a1(scene.a1[i], a3);
      const glm::vec3 a2 = glm::cross(a3, a1);
      const glm::vec3 full = scene.positions[i] + style.base_offset * a1;
      const glm::vec3 centre = b + g * (full - b);
      const Status st = i < scene.status.size() ? scene.status[i] : Status::unbonded;
      const Rgba8 status = pack_rgba(status_colour(st, scene.palette));
      const glm::vec3 to_eye = centre - view.eye;
      const bool near = glm::dot(to_eye, to_eye) < near2;
      const Base base = i < scene.base.size() ? scene.base[i] : Base::other;
      const Rgba8 base_col = near ? pack_rgba(base_colour(base)) : status;
      spheres.instances.push_back(
          instance(ellipsoid(centre, a1, a2, a3, g * style.base_semi_axes), base_col));
      spheres.nucleotides.push_back(std::int32_t(i));
      spheres.fine.push_back(fine);
      ++counts.base_ellipsoids;
      counts.base_coloured += near ? 1 : 0;
      sticks.instances.push_back(instance(stick(b, centre, g * style.base_stick_radius), status));
      sticks.nucleotides.push_back(std::int32_t(i));
      sticks.fine.push_back(fine);
      ++counts.base_sticks;
    }
    if (entries == 0) {  // nothing of the strand in view: one unused entry keeps the chain valid
      layer.inside_colours.push_back(strand_colour);
      layer.contour_colours.push_back(strand_colour);
      layer.colour_nucleotides.push_back(-1);
      entries = 1;
    }
    chain.colour_count = entries;
    layer.chains.push_back(chain);
  }
  // A batch all of one level of detail needs no per-instance marks.
  for (MeshBatch* batch : {&spheres, &sticks}) {
    const auto fine = std::size_t(std::count(batch->fine.begin(), batch->fine.end(), std::uint8_t(1)));
    batch->coarse = fine < batch->instances.size() || batch->instances.empty();
    if (fine == 0 || fine == batch->instances.size()) batch->fine.clear();
    batch->tiny = all_tiny && batch->coarse && batch->fine.empty() && !batch->instances.empty();
  }
  layer.meshes.push_back(std::move(spheres));
  layer.meshes.push_back(std::move(sticks));
  return counts;
}

namespace {

class AllNt final : public Representation {
 public:
  const char* name() const override { return "all-nt"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    DrawLayer layer;
    layer.ao_radius = 0.8f;
    layer.halo_depth_threshold = 0.3f;
    append_all_nt(scene, view, 1.0f, layer);
    out.layers.push_back(std::move(layer));
  }
};

}  // namespace

const Representation& detail::all_nt_representation() {
  static const AllNt rep;
  return rep;
}

}  // namespace synopset::renderer
