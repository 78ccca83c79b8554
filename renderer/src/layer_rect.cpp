#include "layer_rect.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace synopset::renderer {

glm::ivec4 layer_rect(const DrawLayer& layer, const View& view, float margin) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  const float ty = std::tan(0.5f * view.fov_y);
  bool whole = false;
  // Silhouette bound of a sphere: radius over depth, stretched off-axis (the bound the impostor vertex
  // shader uses).
  auto add = [&](glm::vec3 c, float radius) {
    const float depth = view.depth_of(c);
    if (depth - radius <= view.near_plane) {
      whole = true;
      return;
    }
    const glm::vec2 p = view.project(c);
    const float d = glm::length(c - view.eye);
    const float cos_t = depth / d;
    const float r_px = 1.1f * radius / (cos_t * cos_t) * float(view.height) / (2.0f * ty * depth);
    lo = glm::min(lo, p - r_px);
    hi = glm::max(hi, p + r_px);
  };
  for (const SphereInstance& s : layer.spheres) {
    add(glm::vec3(s.centre_radius), s.centre_radius.w);
    if (whole) return {0, 0, view.width, view.height};
  }
  // A unit mesh under `model` lies in the sphere about its centre (the origin for spheres, z = 0.5 on
  // the cylinder's axis) whose radius sums the transformed axes' lengths.
  for (const MeshBatch& batch : layer.meshes) {
    const float half_z = batch.kind == MeshKind::cylinder ? 0.5f : 1.0f;
    const float centre_z = batch.kind == MeshKind::cylinder ? 0.5f : 0.0f;
    for (const MeshInstance& m : batch.instances) {
      const glm::vec3 x(m.model[0]), y(m.model[1]), z(m.model[2]);
      add(glm::vec3(m.model[3]) + centre_z * z, glm::length(x) + glm::length(y) + half_z * glm::length(z));
      if (whole) return {0, 0, view.width, view.height};
    }
  }
  if (lo.x > hi.x) return {0, 0, 0, 0};
  lo = glm::max(glm::floor(lo - margin), glm::vec2(0.0f));
  hi = glm::min(glm::ceil(hi + margin), glm::vec2(float(view.width), float(view.height)));
  return {int(lo.x), int(lo.y), int(std::max(hi.x, lo.x)), int(std::max(hi.y, lo.y))};
}

}  // namespace synopset::renderer
