// oxDNA's f4 mesh: DNAInteraction::_f4, _f4Dsin, _fakef4, _fakef4D and Mesh::build, in its order of
// operations, so that the tabulated values equal oxDNA's to rounding.
#include "hb_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace synopset::analysis::detail {
namespace {

// oxDNA's _fakef4 / _fakef4D for the HB angles: acos of x outside [-1, 1] is NaN, and f4 of NaN is 0.
double mesh_value(double x, const F4Params& p) {
  return f4_exact(std::acos(x), p);
}
double mesh_derivative(double x, const F4Params& p) {
  return -f4_derivative_over_sin(std::acos(x), p);
}

}  // namespace

double f4_exact(double theta, const F4Params& p) {
  double t = theta - p.theta0;
  if (t < 0) t = -t;
  if (!(t < p.tc)) return 0.0;  // also NaN
  if (t > p.ts) return p.b * (p.tc - t) * (p.tc - t);
  return 1.0 - p.a * t * t;
}

double f4_derivative_over_sin(double theta, const F4Params& p) {
  double m = 1.0;
  double tt = theta - p.theta0;
  // f4 is even in theta - theta0; its derivative changes sign below theta0.
  if (tt < 0) {
    tt = -tt;
    m = -1.0;
  }
  if (!(tt < p.tc)) return 0.0;
  const double sin_theta = std::sin(theta);
  if (tt > p.ts) return m * 2 * p.b * (tt - p.tc) / sin_theta;
  if (sin_theta * sin_theta > 1e-8) return -m * 2 * p.a * tt / sin_theta;
  return -m * 2 * p.a;
}

F4Mesh::F4Mesh(const F4Params& p)
    : x_low_(std::cos(std::min(kPiF, p.theta0 + p.tc))), x_upp_(std::cos(std::max(0.0, p.theta0 - p.tc))) {
  const double dx = (x_upp_ - x_low_) / p.points;
  delta_ = dx;
  inv_sqr_delta_ = 1 / (dx * dx);
  segments_.resize(static_cast<std::size_t>(p.points) + 1);
  for (int i = 0; i <= p.points; ++i) {
    const double x = x_low_ + i * dx;
    const double fx0 = mesh_value(x, p), fx1 = mesh_value(x + dx, p);
    const double derx0 = mesh_derivative(x, p), derx1 = mesh_derivative(x + dx, p);
    Segment& s = segments_[static_cast<std::size_t>(i)];
    s.a = fx0;
    s.b = derx0;
    s.d = (2 * (fx0 - fx1) + (derx0 + derx1) * dx) / dx;
    s.c = fx1 - fx0 - (derx0 + s.d) * dx;
  }
}

const HbMeshes& hb_meshes() {
  static const HbMeshes meshes;
  return meshes;
}

}  // namespace synopset::analysis::detail
