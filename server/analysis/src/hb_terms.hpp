// Private: the radial and angular factors of the HB term, inlined into the pair search.
#pragma once
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace synopset::analysis::detail {

inline constexpr double kHbSiteOffset = 0.4;
inline constexpr double kRadialLow = 0.276908;   // f1 is zero below
inline constexpr double kRadialHigh = 0.783775;  // and above
inline constexpr double kRadialBlendLow = 0.34;
inline constexpr double kRadialBlendHigh = 0.70;

// f1 / eps.
inline double radial(double r) {
  constexpr double a = 8.0, r0 = 0.4, rc = 0.75, b_low = -126.243, b_high = -7.87708;
  if (r <= kRadialLow || r >= kRadialHigh) return 0.0;
  if (r <= kRadialBlendLow) return b_low * (r - kRadialLow) * (r - kRadialLow);
  if (r > kRadialBlendHigh) return b_high * (r - kRadialHigh) * (r - kRadialHigh);
  const double e = 1.0 - std::exp(-a * (r - r0));
  const double ec = 1.0 - std::exp(-a * (rc - r0));
  return e * e - ec * ec;
}

struct AngularParams {
  double theta0, a, b, ts, tc;
};
inline constexpr AngularParams kTheta1{0.0, 1.5, 4.16038, 0.7, 0.952381};  // also theta2, theta3
inline constexpr AngularParams kTheta4{M_PI, 0.46, 0.133855, 0.7, 3.10559};
inline constexpr AngularParams kTheta7{M_PI / 2, 4.0, 17.0526, 0.45, 0.555556};  // also theta8

inline double angular(double cos_theta, const AngularParams& p) {
  const double t = std::fabs(std::acos(std::clamp(cos_theta, -1.0, 1.0)) - p.theta0);
  if (t < p.ts) return 1.0 - p.a * t * t;
  if (t < p.tc) return p.b * (p.tc - t) * (p.tc - t);
  return 0.0;
}

// Cheap necessary conditions on the cosines (before any acos): f4 is zero outside (theta0 - tc, theta0 + tc).
inline bool angular_may_be_nonzero_theta1(double c) {
  return c > 0.57974 - 1e-4;
}  // cos(0.952381)
inline bool angular_may_be_nonzero_theta7(double c) {
  return std::fabs(c) < 0.52742 + 1e-4;
}  // sin(0.555556)

// E_HB from the separation of the HB sites r_hb (already minimum-imaged) and the vectors.
inline double hb_energy_from_separation(const glm::dvec3& r_hb, const glm::dvec3& a1, const glm::dvec3& a3,
                                        const glm::dvec3& b1, const glm::dvec3& b3, double eps) {
  // Cheapest rejections first: theta1 needs no distance, then the radial range, then the other cosines.
  const double c1 = -glm::dot(a1, b1);
  if (!angular_may_be_nonzero_theta1(c1)) return 0.0;
  const double r2 = glm::dot(r_hb, r_hb);
  if (r2 <= kRadialLow * kRadialLow || r2 >= kRadialHigh * kRadialHigh) return 0.0;
  const double r = std::sqrt(r2);
  const glm::dvec3 u = r_hb / r;
  const double c2 = -glm::dot(b1, u), c3 = glm::dot(a1, u);
  if (!angular_may_be_nonzero_theta1(c2) || !angular_may_be_nonzero_theta1(c3)) return 0.0;
  const double c7 = -glm::dot(b3, u), c8 = glm::dot(a3, u);
  if (!angular_may_be_nonzero_theta7(c7) || !angular_may_be_nonzero_theta7(c8)) return 0.0;
  double e = eps * radial(r);
  if (e == 0.0) return 0.0;
  e *= angular(c1, kTheta1) * angular(c2, kTheta1) * angular(c3, kTheta1);
  if (e == 0.0) return 0.0;
  e *= angular(c7, kTheta7) * angular(c8, kTheta7);
  if (e == 0.0) return 0.0;
  return e * angular(glm::dot(a3, b3), kTheta4);
}

}  // namespace synopset::analysis::detail
