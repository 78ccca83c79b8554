// Private: the HB term as oxDNA computes it (radial f1 analytic, angular f4 from its meshes), inlined into
// the pair search.
#pragma once
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "hb_mesh.hpp"
#include "synopset/analysis/hbond.hpp"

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

// The cosines of the six angles (hbond.md's table), one definition each for the pair search and the
// terms of one pair. u = r_hb / |r_hb|.
inline double cos_theta1(const glm::dvec3& a1, const glm::dvec3& b1) {
  return -glm::dot(a1, b1);
}
inline double cos_theta2(const glm::dvec3& b1, const glm::dvec3& u) {
  return -glm::dot(b1, u);
}
inline double cos_theta3(const glm::dvec3& a1, const glm::dvec3& u) {
  return glm::dot(a1, u);
}
inline double cos_theta4(const glm::dvec3& a3, const glm::dvec3& b3) {
  return glm::dot(a3, b3);
}
inline double cos_theta7(const glm::dvec3& b3, const glm::dvec3& u) {
  return -glm::dot(b3, u);
}
inline double cos_theta8(const glm::dvec3& a3, const glm::dvec3& u) {
  return glm::dot(a3, u);
}

// E_HB from the separation of the HB sites r_hb (already minimum-imaged) and the vectors.
// Cheapest rejections first (theta1 needs no distance). A cosine at or below the low end of a theta1 /
// theta7 mesh, or at or above the high end of the theta7 mesh, is where oxDNA's mesh value is 0 or
// below 1e-12 (hb_mesh_test): E_HB is taken as 0 there, as the analytic f4 is.
inline double hb_energy_from_separation(const glm::dvec3& r_hb, const glm::dvec3& a1, const glm::dvec3& a3,
                                        const glm::dvec3& b1, const glm::dvec3& b3, double eps,
                                        const HbMeshes& m) {
  const double c1 = cos_theta1(a1, b1);
  if (c1 <= m.theta1.x_low()) return 0.0;
  const double r2 = glm::dot(r_hb, r_hb);
  if (r2 <= kRadialLow * kRadialLow || r2 >= kRadialHigh * kRadialHigh) return 0.0;
  const double r = std::sqrt(r2);
  const glm::dvec3 u = r_hb / r;
  const double c2 = cos_theta2(b1, u), c3 = cos_theta3(a1, u);
  if (c2 <= m.theta1.x_low() || c3 <= m.theta1.x_low()) return 0.0;
  const double c7 = cos_theta7(b3, u), c8 = cos_theta8(a3, u);
  const auto outside7 = [&](double c) { return c <= m.theta7.x_low() || c >= m.theta7.x_upp(); };
  if (outside7(c7) || outside7(c8)) return 0.0;
  // oxDNA's order: f1 * f4(theta1) * f4(theta2) * f4(theta3) * f4(theta4) * f4(theta7) * f4(theta8).
  return radial(r, eps) * m.theta1.query(c1) * m.theta1.query(c2) * m.theta1.query(c3) *
         m.theta4.query(cos_theta4(a3, b3)) * m.theta7.query(c7) * m.theta7.query(c8);
}

// Every factor of E_HB for one pair, from the same cosines, radial part and meshes as
// hb_energy_from_separation, whose value is `energy` (the factors' product, except where that function
// takes E_HB as 0 at a mesh end).
inline HbTerms hb_terms_from_separation(const glm::dvec3& r_hb, const glm::dvec3& a1, const glm::dvec3& a3,
                                        const glm::dvec3& b1, const glm::dvec3& b3, double eps,
                                        const HbMeshes& m) {
  HbTerms t;
  t.r_hb = std::sqrt(glm::dot(r_hb, r_hb));
  const glm::dvec3 u = t.r_hb > 0 ? r_hb / t.r_hb : glm::dvec3(0.0);
  const double c[6] = {cos_theta1(a1, b1), cos_theta2(b1, u), cos_theta3(a1, u),
                       cos_theta4(a3, b3), cos_theta7(b3, u), cos_theta8(a3, u)};
  const F4Mesh* mesh[6] = {&m.theta1, &m.theta1, &m.theta1, &m.theta4, &m.theta7, &m.theta7};
  t.f1 = radial(t.r_hb, eps);
  for (int k = 0; k < 6; ++k) {
    t.theta[k] = std::acos(std::clamp(c[k], -1.0, 1.0));
    t.f4[k] = mesh[k]->query(c[k]);
  }
  t.energy = hb_energy_from_separation(r_hb, a1, a3, b1, b3, eps, m);
  return t;
}

}  // namespace synopset::analysis::detail
