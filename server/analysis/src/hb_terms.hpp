// Private: the HB term as oxDNA computes it (radial f1 analytic, angular f4 from its meshes), inlined into
// the pair search.
#pragma once
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "hb_mesh.hpp"

namespace synopset::analysis::detail {

// oxDNA's float constants (POS_BASE, HYDR_RCLOW, ...), promoted to double.
inline constexpr double kHbSiteOffset = 0.4f;
inline constexpr double kRadialLow = 0.276908f;   // f1 is zero below
inline constexpr double kRadialHigh = 0.783775f;  // and above
inline constexpr double kRadialBlendLow = 0.34f;
inline constexpr double kRadialBlendHigh = 0.7f;

// A nucleotide's a1 and a3 as oxDNA holds them after reading a configuration: both normalised, then a1
// made orthogonal to a3 and normalised again (SimBackend::_read_next_configuration). oxDNA refuses null
// vectors; here they stay null (no NaN), so such a nucleotide pairs with nothing.
struct Orientation {
  glm::dvec3 a1, a3;
};
inline glm::dvec3 unit_or_null(const glm::dvec3& v) {
  const double length = std::sqrt(glm::dot(v, v));
  return length > 0 ? v / length : glm::dvec3(0.0);
}
inline Orientation oxdna_orientation(const glm::dvec3& a1, const glm::dvec3& a3) {
  const glm::dvec3 b1 = unit_or_null(a1), b3 = unit_or_null(a3);
  return {unit_or_null(b1 - b3 * glm::dot(b1, b3)), b3};
}

// f1 for well depth eps, oxDNA's _f1.
inline double radial(double r, double eps) {
  constexpr double a = 8.f, r0 = 0.4f, rc = 0.75f, b_low = -126.243f, b_high = -7.87708f;
  if (!(r < kRadialHigh)) return 0.0;
  if (r > kRadialBlendHigh) return eps * b_high * (r - kRadialHigh) * (r - kRadialHigh);
  if (r > kRadialBlendLow) {
    const double e = 1 - std::exp(-(r - r0) * a), ec = 1 - std::exp(-(rc - r0) * a);
    return eps * (e * e) - eps * (ec * ec);
  }
  if (r > kRadialLow) return eps * b_low * (r - kRadialLow) * (r - kRadialLow);
  return 0.0;
}

// E_HB from the separation of the HB sites r_hb (already minimum-imaged) and the vectors.
// Cheapest rejections first (theta1 needs no distance). A cosine at or below the low end of a theta1 /
// theta7 mesh, or at or above the high end of the theta7 mesh, is where oxDNA's mesh value is 0 or
// below 1e-12 (hb_mesh_test): E_HB is taken as 0 there, as the analytic f4 is.
inline double hb_energy_from_separation(const glm::dvec3& r_hb, const glm::dvec3& a1, const glm::dvec3& a3,
                                        const glm::dvec3& b1, const glm::dvec3& b3, double eps,
                                        const HbMeshes& m) {
  const double c1 = -glm::dot(a1, b1);
  if (c1 <= m.theta1.x_low()) return 0.0;
  const double r2 = glm::dot(r_hb, r_hb);
  if (r2 <= kRadialLow * kRadialLow || r2 >= kRadialHigh * kRadialHigh) return 0.0;
  const double r = std::sqrt(r2);
  const glm::dvec3 u = r_hb / r;
  const double c2 = -glm::dot(b1, u), c3 = glm::dot(a1, u);
  if (c2 <= m.theta1.x_low() || c3 <= m.theta1.x_low()) return 0.0;
  const double c7 = -glm::dot(b3, u), c8 = glm::dot(a3, u);
  const auto outside7 = [&](double c) { return c <= m.theta7.x_low() || c >= m.theta7.x_upp(); };
  if (outside7(c7) || outside7(c8)) return 0.0;
  // oxDNA's order: f1 * f4(theta1) * f4(theta2) * f4(theta3) * f4(theta4) * f4(theta7) * f4(theta8).
  return radial(r, eps) * m.theta1.query(c1) * m.theta1.query(c2) * m.theta1.query(c3) *
         m.theta4.query(glm::dot(a3, b3)) * m.theta7.query(c7) * m.theta7.query(c8);
}

}  // namespace synopset::analysis::detail
