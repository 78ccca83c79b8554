// Private: the angular factors f4 of the HB term as oxDNA evaluates them, a cubic Hermite mesh over
// x = cos(theta) per angle (oxDNA's Mesh::build / Mesh::query; hbond.md "How oxDNA really evaluates f4").
#pragma once
#include <vector>

namespace synopset::analysis::detail {

/// oxDNA's constants are C `float` literals promoted to double; so is its PI.
inline constexpr double kPiF = static_cast<double>(3.14159265358979323846f);
/// FLT_EPSILON: oxDNA queries x >= x_upp at x_upp - FLT_EPSILON.
inline constexpr double kFltEpsilon = static_cast<double>(1.1920928955078125e-7f);

/// f4(theta) = 1 - a t^2 for t <= ts, b (tc - t)^2 for ts < t < tc, 0 beyond, t = |theta - theta0|; the
/// mesh has `points` segments over [cos(min(pi, theta0 + tc)), cos(max(0, theta0 - tc))].
struct F4Params {
  double theta0, a, b, ts, tc;
  int points;
};

inline constexpr F4Params kTheta1{0.0, 1.5f, 4.16038f, 0.7f, 0.952381f, 6};  // also theta2, theta3
inline constexpr F4Params kTheta4{kPiF, 0.46f, 0.133855f, 0.7f, 3.10559f, 250};
inline constexpr F4Params kTheta7{kPiF * 0.5, 4.f, 17.0526f, 0.45f, 0.555556f, 12};  // also theta8; PI * 0.5f

/// f4 of `p` at angle `theta` (radians), oxDNA's _f4: 0 when theta is NaN.
double f4_exact(double theta, const F4Params& p);
/// oxDNA's _f4Dsin: df4/dtheta / sin(theta), with its sign rule m and its sin^2 <= 1e-8 branch.
double f4_derivative_over_sin(double theta, const F4Params& p);

/// One f4 mesh: value and derivative with respect to x at points[0..N] (x_low + i delta), cubic between.
class F4Mesh {
 public:
  /// Builds the mesh of `p` as oxDNA's Mesh::build does (same operations, same order).
  explicit F4Mesh(const F4Params& p);

  /// oxDNA's Mesh::query: the first value below x_low, x_upp - FLT_EPSILON at or above x_upp. A NaN
  /// (from a null vector in a file) gets the first value too, never an out-of-range segment.
  double query(double x) const {
    if (!(x > x_low_)) return segments_[0].a;
    if (x >= x_upp_) x = x_upp_ - kFltEpsilon;
    const int i = static_cast<int>((x - x_low_) / delta_);
    const double dx = x - x_low_ - delta_ * i;
    const Segment& s = segments_[i];
    return s.a + dx * (s.b + dx * (s.c + dx * s.d) * inv_sqr_delta_);
  }
  double x_low() const { return x_low_; }
  double x_upp() const { return x_upp_; }

 private:
  struct Segment {
    double a, b, c, d;
  };
  double x_low_, x_upp_, delta_, inv_sqr_delta_;
  std::vector<Segment> segments_;  // points + 1 entries, as oxDNA's A, B, C, D
};

/// The three distinct meshes of the HB term (theta2 and theta3 use theta1's, theta8 uses theta7's).
struct HbMeshes {
  F4Mesh theta1{kTheta1}, theta4{kTheta4}, theta7{kTheta7};
};

/// The meshes, built on first use (thread-safe); the reference stays valid for the program's life.
const HbMeshes& hb_meshes();

}  // namespace synopset::analysis::detail
