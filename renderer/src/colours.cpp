#include <algorithm>
#include <array>

#include <glm/glm.hpp>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

Rgba8 pack_rgba(glm::vec3 rgb, float alpha) {
  const auto byte = [](float v) { return Rgba8(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return byte(rgb.r) | (byte(rgb.g) << 8) | (byte(rgb.b) << 16) | (byte(alpha) << 24);
}

glm::vec4 unpack_rgba(Rgba8 c) {
  return glm::vec4(float(c & 0xff), float((c >> 8) & 0xff), float((c >> 16) & 0xff), float(c >> 24)) / 255.0f;
}

glm::vec3 status_colour(Status s) {
  switch (s) {
    case Status::correct:
      return {0.16f, 0.63f, 0.24f};
    case Status::single:
      return {0.66f, 0.89f, 0.55f};
    case Status::unbonded:
      return {0.62f, 0.62f, 0.62f};
    case Status::incorrect:
    case Status::single_bonded:
      return {0.86f, 0.13f, 0.13f};
  }
  return {0.0f, 0.0f, 0.0f};
}

glm::vec3 identity_colour(int strand_index) {
  // Categorical palette without pure greens/reds/greys, which mean status.
  static constexpr std::array<glm::vec3, 12> kPalette{{{0.26f, 0.45f, 0.77f},
                                                       {0.97f, 0.60f, 0.13f},
                                                       {0.55f, 0.36f, 0.72f},
                                                       {0.09f, 0.75f, 0.81f},
                                                       {0.89f, 0.47f, 0.76f},
                                                       {0.74f, 0.74f, 0.13f},
                                                       {0.55f, 0.34f, 0.29f},
                                                       {0.12f, 0.24f, 0.53f},
                                                       {0.98f, 0.82f, 0.35f},
                                                       {0.40f, 0.76f, 0.65f},
                                                       {0.78f, 0.62f, 0.90f},
                                                       {0.96f, 0.70f, 0.60f}}};
  return kPalette[std::size_t(std::max(strand_index, 0)) % kPalette.size()];
}

glm::vec3 base_colour(Base b) {
  switch (b) {
    case Base::A:
      return {0.91f, 0.30f, 0.24f};
    case Base::T:
      return {0.95f, 0.77f, 0.06f};
    case Base::C:
      return {0.20f, 0.60f, 0.86f};
    case Base::G:
      return {0.18f, 0.80f, 0.44f};
    case Base::other:
      return {0.70f, 0.70f, 0.70f};
  }
  return {0.7f, 0.7f, 0.7f};
}

QualitySettings quality_settings(Quality q) {
  QualitySettings s;
  if (q == Quality::interactive) {
    s.ao_samples = 6;
    s.resolution_scale = 0.5f;
    s.halo_inner_ring = false;
    s.smoothing_radius_px = 0;  // tube normals are already smooth; the filter is the full preset's
  } else {
    s.ao_samples = 16;
    s.resolution_scale = 1.0f;
    s.smoothing_radius_px = 2;
  }
  return s;
}

}  // namespace synopset::renderer
