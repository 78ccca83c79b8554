#include "synopset/renderer/ballchain.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace synopset::renderer {
namespace {

glm::vec3 catmull_rom(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float t) {
  const float t2 = t * t, t3 = t2 * t;
  return 0.5f * ((2.0f * p1) + (-p0 + p2) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t2 +
                 (-p0 + 3.0f * p1 - 3.0f * p2 + p3) * t3);
}

/// Walks the chain by arc length, emitting a sample about every `step_for(p)` world units (carried
/// across control points, so dense control points do not mean dense spheres); the first and last
/// points are always emitted. Calls emit(position, c, tangent, dc_ds).
template <class StepFn, class Emit>
void walk_chain(const ChainSpec& chain, StepFn step_for, Emit emit) {
  const auto& p = chain.points;
  const std::size_t n = p.size();
  if (n == 0) return;
  if (n == 1) {
    emit(p[0], chain.c[0], glm::vec3(1, 0, 0), 0.0f);
    return;
  }
  glm::vec3 last_tangent(1, 0, 0);
  float last_dc_ds = 0.0f;
  float to_next = 0.0f;  // arc length left until the next sample
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::vec3 a = p[i], b = p[i + 1];
    const float len = glm::length(b - a);
    if (len <= 1e-7f) continue;
    const float dc_ds = (chain.c[i + 1] - chain.c[i]) / len;
    const glm::vec3 p0 = i > 0 ? p[i - 1] : 2.0f * a - b;
    const glm::vec3 p3 = i + 2 < n ? p[i + 2] : 2.0f * b - a;
    const glm::vec3 straight = (b - a) / len;
    // A sharp bend (straight chains) always gets a sphere at its corner.
    if (!chain.smooth && i > 0 && glm::dot(straight, last_tangent) < 0.985f) to_next = 0.0f;
    const float step = std::max(step_for(a), 1e-6f);
    float s = to_next;
    for (; s < len; s += step) {
      const float t = s / len;
      glm::vec3 q = glm::mix(a, b, t), tan = straight;
      if (chain.smooth) {
        q = catmull_rom(p0, a, b, p3, t);
        const glm::vec3 d = catmull_rom(p0, a, b, p3, std::min(t + 0.01f, 1.0f)) -
                            catmull_rom(p0, a, b, p3, std::max(t - 0.01f, 0.0f));
        if (glm::length(d) > 1e-9f) tan = glm::normalize(d);
      }
      emit(q, glm::mix(chain.c[i], chain.c[i + 1], t), tan, dc_ds);
    }
    to_next = s - len;
    last_dc_ds = dc_ds;
    last_tangent = straight;
  }
  emit(p[n - 1], chain.c[n - 1], last_tangent, last_dc_ds);
}

}  // namespace

std::vector<SplineSample> sample_chain(const ChainSpec& chain, float step) {
  std::vector<SplineSample> out;
  walk_chain(
      chain, [step](glm::vec3) { return step; },
      [&](glm::vec3 p, float c, glm::vec3 t, float) {
        out.push_back({p, c, t});
      });
  return out;
}

void append_ballchain(const ChainSpec& chain, const View& view, DrawLayer& out,
                      const BallchainOptions& options) {
  if (chain.points.empty() || chain.points.size() != chain.c.size()) return;
  ChainParams params;
  params.colour_offset = std::uint32_t(out.inside_colours.size());
  // Entries before this chain's that carry no nucleotide (layers filled by hand) stay -1.
  out.colour_nucleotides.resize(out.inside_colours.size(), -1);
  if (chain.inside.empty()) {
    out.inside_colours.push_back(0xffffffffu);
    out.contour_colours.push_back(0xffffffffu);
    out.colour_nucleotides.push_back(-1);
  } else {
    out.inside_colours.insert(out.inside_colours.end(), chain.inside.begin(), chain.inside.end());
    for (std::size_t i = 0; i < chain.inside.size(); ++i) {
      out.contour_colours.push_back(i < chain.contour.size() ? chain.contour[i] : chain.inside[i]);
      out.colour_nucleotides.push_back(i < chain.nucleotides.size() ? chain.nucleotides[i] : -1);
    }
  }
  params.colour_count = std::uint32_t(std::max<std::size_t>(chain.inside.size(), 1));
  params.c_min = chain.c.front();
  params.c_max = chain.c.back();
  float length = 0.0f;
  for (std::size_t i = 0; i + 1 < chain.points.size(); ++i)
    length += glm::length(chain.points[i + 1] - chain.points[i]);
  params.cap =
      length > 0.0f && !chain.square_ends ? chain.radius * (params.c_max - params.c_min) / length : 0.0f;
  params.square_ends = chain.square_ends ? 1.0f : 0.0f;
  params.sequential_mix = chain.sequential_mix;
  params.u0 = chain.u0;
  params.u1 = chain.u1;
  params.shade3d = chain.shade3d;
  params.halo = chain.halo;
  params.depth_scale = std::clamp(chain.depth_scale, 0.02f, 1.0f);
  const std::uint32_t id = std::uint32_t(out.chains.size());
  out.chains.push_back(params);

  const float r = chain.radius;
  auto step_for = [&](glm::vec3 p) {
    const float px = view.world_per_pixel(std::max(view.depth_of(p), view.near_plane));
    // Flat chains show every dip of their silhouette: pack their spheres closer. Small spheres may
    // be farther apart: the dip between two spheres s apart is r - sqrt(r^2 - s^2/4); keep it under
    // a quarter pixel (and never beyond 1.2 r).
    const float spacing = chain.shade3d < 0.5f ? std::min(options.spacing, 0.3f) : options.spacing;
    const float r_px = r / px;
    const float dip_limited =
        std::min(2.0f * std::sqrt(std::max(0.5f * r_px - 0.0625f, 0.0f)), 1.2f * r_px) * px;
    const float s = chain.shade3d < 0.5f ? spacing * r : std::max(spacing * r, dip_limited);
    return std::max(s, options.min_spacing_px * px);
  };
  walk_chain(chain, step_for, [&](glm::vec3 p, float c, glm::vec3 tangent, float dc_ds) {
    if (options.cull && !view.sphere_visible(p, r)) return;
    SphereInstance s;
    s.centre_radius = glm::vec4(p, r);
    s.dc_dworld_c = glm::vec4(tangent * dc_ds, c);
    s.chain = id;
    out.spheres.push_back(s);
  });
}

}  // namespace synopset::renderer
