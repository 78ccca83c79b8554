// Picking by ray casting the draw list in view space, with the impostor shader's own tests
// (impostor.frag): the answer is the primitive the GPU shows at the pixel, not an approximation of it.
#include "synopset/renderer/pick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "representation.hpp"

namespace synopset::renderer {
namespace {

constexpr float kNone = std::numeric_limits<float>::infinity();

/// One layer's nearest surface at the pixel.
struct Hit {
  float depth = kNone;
  std::int32_t nucleotide = -1;
  std::optional<Status> band;
};

std::int32_t nucleotide_of(const std::vector<std::int32_t>& ids, std::size_t i) {
  return i < ids.size() ? ids[i] : -1;
}

/// The part of the sequential bar at u (layer.sequential_edges), as the shader picks its colour.
Status band_at(const DrawLayer& layer, float u) {
  const glm::vec4& e = layer.sequential_edges;
  if (u < e.x) return Status::correct;
  if (u < e.y) return Status::single;
  if (u < e.z) return Status::unbonded;
  return Status::incorrect;
}

/// The impostor fragment shader's test for sphere `s` along unit view-space ray `dir`; a nearer hit
/// than `best` replaces it.
void hit_sphere(const DrawLayer& layer, const SphereInstance& s, const glm::mat4& view, glm::vec3 dir,
                glm::vec2 near_far, Hit& best) {
  if (s.chain >= layer.chains.size()) return;
  const ChainParams& ch = layer.chains[s.chain];
  const glm::vec3 c = glm::vec3(view * glm::vec4(glm::vec3(s.centre_radius), 1.0f));
  const float r = s.centre_radius.w;
  const glm::vec3 squash(1.0f, 1.0f, 1.0f / std::clamp(ch.depth_scale, 0.02f, 1.0f));
  const glm::vec3 ds = dir * squash, cs = c * squash;
  const float len_ds = glm::length(ds);
  const glm::vec3 dn = ds / len_ds;
  const float proj = glm::dot(cs, dn);
  const glm::vec3 off = cs - proj * dn;
  const float disc = r * r - glm::dot(off, off);
  if (disc < 0.0f) return;
  const glm::vec3 hit = (proj - std::sqrt(disc)) / len_ds * dir;
  const float depth = -hit.z;
  if (depth < near_far.x || depth > near_far.y || depth >= best.depth) return;
  const glm::vec3 dc = glm::mat3(view) * glm::vec3(s.dc_dworld_c);
  const float cf = s.dc_dworld_c.w + glm::dot(hit - c, dc);
  if (ch.square_ends > 0.5f && (cf < ch.c_min || cf > ch.c_max)) return;
  const float k = std::clamp(std::floor(cf + 0.5f), 0.0f, float(std::max(ch.colour_count, 1u) - 1u));
  best.depth = depth;
  best.band.reset();
  best.nucleotide = nucleotide_of(layer.colour_nucleotides, ch.colour_offset + std::size_t(k));
  if (ch.sequential_mix > 0.5f) {
    const float span = std::max(ch.c_max - ch.c_min + 2.0f * ch.cap, 1e-6f);
    const float u = glm::mix(ch.u0, ch.u1, std::clamp((cf - ch.c_min + ch.cap) / span, 0.0f, 1.0f));
    best.band = band_at(layer, u);
    best.nucleotide = -1;
  }
}

/// Smallest ray parameter t > 0 where origin + t dir meets the unit sphere or the open unit cylinder
/// (radius 1, z in [0, 1]); kNone when it does not.
float unit_mesh_t(MeshKind kind, glm::vec3 o, glm::vec3 d) {
  const bool sphere = kind == MeshKind::sphere;
  const float a = sphere ? glm::dot(d, d) : d.x * d.x + d.y * d.y;
  const float b = sphere ? glm::dot(o, d) : o.x * d.x + o.y * d.y;
  const float cc = (sphere ? glm::dot(o, o) : o.x * o.x + o.y * o.y) - 1.0f;
  const float disc = b * b - a * cc;
  if (a <= 0.0f || disc < 0.0f) return kNone;
  const float root = std::sqrt(disc);
  for (const float t : {(-b - root) / a, (-b + root) / a}) {  // no face culling: the far side counts too
    if (t <= 0.0f) continue;
    const float z = o.z + t * d.z;
    if (sphere || (z >= 0.0f && z <= 1.0f)) return t;
  }
  return kNone;
}

void hit_meshes(const MeshBatch& batch, const glm::mat4& view, glm::vec3 dir, glm::vec2 near_far, Hit& best) {
  for (std::size_t i = 0; i < batch.instances.size(); ++i) {
    const glm::mat4 to_unit = glm::inverse(view * batch.instances[i].model);
    const glm::vec3 o = glm::vec3(to_unit[3]);  // the eye (view-space origin) in unit-mesh space
    const glm::vec3 d = glm::mat3(to_unit) * dir;
    const float t = unit_mesh_t(batch.kind, o, d);
    const float depth = t * -dir.z;  // affine map: the same t in view space
    // A degenerate transform (a stick of length 0) gives no finite t: nothing is drawn there either.
    if (!std::isfinite(depth) || depth < near_far.x || depth > near_far.y || depth >= best.depth) continue;
    best.depth = depth;
    best.band.reset();
    best.nucleotide = nucleotide_of(batch.nucleotides, i);
  }
}

Hit hit_layer(const DrawLayer& layer, const View& view, glm::vec3 dir) {
  Hit best;
  const glm::vec2 near_far(view.near_plane, view.far_plane);
  if (!layer.chains.empty())
    for (const SphereInstance& s : layer.spheres) hit_sphere(layer, s, view.view, dir, near_far, best);
  for (const MeshBatch& batch : layer.meshes) hit_meshes(batch, view.view, dir, near_far, best);
  return best;
}

/// Unit view-space direction through the centre of the pixel that contains (x, y) (top-left origin).
glm::vec3 pixel_ray(const View& view, double x, double y) {
  const float px = float(std::floor(x)) + 0.5f;
  const float py = float(view.height) - (float(std::floor(y)) + 0.5f);  // GL pixels run bottom-up
  const glm::vec2 ndc = glm::vec2(px, py) / glm::vec2(view.width, view.height) * 2.0f - 1.0f;
  const float t = std::tan(0.5f * view.fov_y);
  const float aspect = float(view.width) / float(view.height);
  return glm::normalize(glm::vec3(ndc.x * t * aspect, ndc.y * t, -1.0f));
}

}  // namespace

PickResult pick_draw_list(const DrawList& list, double x, double y) {
  PickResult out;
  const View& view = list.view;
  if (!(x >= 0.0 && y >= 0.0 && x < double(view.width) && y < double(view.height))) return out;
  const glm::vec3 dir = pixel_ray(view, x, y);
  float best_opacity = -1.0f;
  for (const DrawLayer& layer : list.layers) {
    if (layer.opacity <= 0.0f || layer.opacity < best_opacity) continue;
    const Hit h = hit_layer(layer, view, dir);
    if (h.depth == kNone) continue;
    best_opacity = layer.opacity;
    out.hit = true;
    out.nucleotide = h.nucleotide;
    out.band = h.band;
    out.depth = h.depth;
  }
  return out;
}

PickResult pick(const Scene& scene, double x, double y) {
  return pick_draw_list(build_draw_list(scene), x, y);
}

}  // namespace synopset::renderer
