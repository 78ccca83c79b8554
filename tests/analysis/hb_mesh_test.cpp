// oxDNA's f4 meshes (issue 15) against an independent reference and against the analytic f4.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "synopset/analysis/hbond.hpp"

using synopset::analysis::hb_angular_factor;
using synopset::analysis::HbAngle;

namespace {

struct Row {
  HbAngle angle;
  double cos_theta, value;
};

// Output of tests/analysis/hb_mesh_reference.py (hbond.md's recipe in Python, written separately).
const std::vector<Row> kReference = {
    {HbAngle::theta1, 1, 0.99999964237212413},
    {HbAngle::theta1, 0.99500416527802582, 0.98500000476897864},
    {HbAngle::theta1, 0.93937271284737889, 0.81625001501393746},
    {HbAngle::theta1, 0.82533561490967833, 0.46000008927496505},
    {HbAngle::theta1, 0.75180572914089505, 0.22650366518387219},
    {HbAngle::theta1, 0.62160996827066439, 0.011397646535295789},
    {HbAngle::theta1, 0.58168308946388358, 2.3381972719642029e-05},
    {HbAngle::theta4, -1, 0.99999999999998601},
    {HbAngle::theta4, -0.99995000041666526, 0.99995399999816648},
    {HbAngle::theta4, -0.99875026039496628, 0.99884999941707031},
    {HbAngle::theta4, -0.8011436155469337, 0.81064502371884284},
    {HbAngle::theta4, -0.029199522301288815, 0.32742107673719179},
    {HbAngle::theta4, 0.87758256189037276, 0.0288181185800413},
    {HbAngle::theta4, 0.99875026039496628, 1.1563168447548035e-05},
    {HbAngle::theta7, 6.123233995736766e-17, 0.99999999999999234},
    {HbAngle::theta7, 0.19866933079506124, 0.84000415683622831},
    {HbAngle::theta7, -0.38941834230865036, 0.35803202397291328},
    {HbAngle::theta7, -0.47942553860420295, 0.052559492321092104},
    {HbAngle::theta7, 0.52268722893065922, 0.00052313635491871291},
};

// The same mesh serves each angle with equal constants (oxDNA's HYDR_THETA2/3 = THETA1's, THETA8 = 7's).
std::vector<HbAngle> angles_like(HbAngle a) {
  if (a == HbAngle::theta1) return {HbAngle::theta1, HbAngle::theta2, HbAngle::theta3};
  if (a == HbAngle::theta7) return {HbAngle::theta7, HbAngle::theta8};
  return {a};
}

// hbond.md's analytic f4 (double constants), for comparison only.
double analytic_f4(HbAngle a, double cos_theta) {
  const bool t4 = a == HbAngle::theta4, t7 = a == HbAngle::theta7 || a == HbAngle::theta8;
  const double theta0 = t4 ? M_PI : t7 ? M_PI / 2 : 0.0;
  const double A = t4 ? 0.46 : t7 ? 4.0 : 1.5, B = t4 ? 0.133855 : t7 ? 17.0526 : 4.16038;
  const double ts = t4 ? 0.7 : t7 ? 0.45 : 0.7, tc = t4 ? 3.10559 : t7 ? 0.555556 : 0.952381;
  const double t = std::fabs(std::acos(std::fmax(-1.0, std::fmin(1.0, cos_theta))) - theta0);
  return t < ts ? 1 - A * t * t : t < tc ? B * (tc - t) * (tc - t) : 0.0;
}

}  // namespace

TEST_CASE("each f4 mesh equals an independent reference of oxDNA's Mesh::build / query", "[hbond][mesh]") {
  for (const Row& row : kReference)
    for (HbAngle a : angles_like(row.angle)) {
      INFO("angle " << static_cast<int>(a) << " cos " << row.cos_theta);
      CHECK(hb_angular_factor(a, row.cos_theta) == Approx(row.value).margin(1e-12));
    }
}

TEST_CASE("the 6- and 12-point meshes depart from the analytic f4 by up to about 1 %", "[hbond][mesh]") {
  for (HbAngle a : {HbAngle::theta1, HbAngle::theta4, HbAngle::theta7}) {
    double worst_abs = 0.0, worst_rel = 0.0;  // relative where f4 > 0.05
    for (int k = 0; k <= 20000; ++k) {
      const double x = -1.0 + k * 1e-4;
      const double exact = analytic_f4(a, x), mesh = hb_angular_factor(a, x);
      worst_abs = std::max(worst_abs, std::fabs(mesh - exact));
      if (exact > 0.05) worst_rel = std::max(worst_rel, std::fabs(mesh - exact) / exact);
    }
    INFO("angle " << static_cast<int>(a) << " worst |mesh - f4| " << worst_abs << ", relative " << worst_rel);
    if (a == HbAngle::theta4) {  // 250 points: close to the formula
      CHECK(worst_rel < 1e-5);
    } else {  // hb_mesh_reference.py gives 0.8 % (theta1), 1.0 % (theta7)
      CHECK(worst_rel > 5e-3);
      CHECK(worst_rel < 2e-2);
    }
    CHECK(worst_abs < 5e-3);
  }
}

TEST_CASE("beyond the ends where f4 vanishes the mesh value is below 1e-12", "[hbond][mesh]") {
  // The pair search takes E_HB = 0 there without querying the mesh (hb_terms.hpp).
  for (double x : {-1.0, 0.3, std::cos(0.952381) - 1e-6})
    CHECK(std::fabs(hb_angular_factor(HbAngle::theta1, x)) < 1e-12);
  for (double x : {-1.0, -std::sin(0.555556) - 1e-6, std::sin(0.555556) + 1e-6, 1.0})
    CHECK(std::fabs(hb_angular_factor(HbAngle::theta7, x)) < 1e-12);
  CHECK(std::fabs(hb_angular_factor(HbAngle::theta4, 1.0)) < 1e-12);
  // Where f4 does not vanish, the ends are 1 (theta1 at cos 1, theta4 at cos -1), not 0.
  CHECK(hb_angular_factor(HbAngle::theta1, 1.0 + 1e-9) == Approx(1.0).margin(1e-6));
  CHECK(hb_angular_factor(HbAngle::theta4, -1.0 - 1e-9) == Approx(1.0).margin(1e-12));
}
