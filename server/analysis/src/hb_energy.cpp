// The oxDNA hydrogen-bonding term as oxDNA computes it: hbond.md's formulas, f4 from oxDNA's meshes.
#include <cmath>

#include <glm/geometric.hpp>

#include "hb_terms.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/unwrap.hpp"

namespace synopset::analysis {

double hb_energy_geometry(const glm::dvec3& r_p, const glm::dvec3& a1, const glm::dvec3& a3,
                          const glm::dvec3& r_q, const glm::dvec3& b1, const glm::dvec3& b3,
                          const glm::dvec3& box, double eps) {
  const detail::Orientation p = detail::oxdna_orientation(a1, a3), q = detail::oxdna_orientation(b1, b3);
  const glm::dvec3 r_hb = minimum_image(r_q - r_p, box) + detail::kHbSiteOffset * (q.a1 - p.a1);
  return detail::hb_energy_from_separation(r_hb, p.a1, p.a3, q.a1, q.a3, eps, detail::hb_meshes());
}

double hb_angular_factor(HbAngle angle, double cos_theta) {
  const detail::HbMeshes& m = detail::hb_meshes();
  switch (angle) {
    case HbAngle::theta4:
      return m.theta4.query(cos_theta);
    case HbAngle::theta7:
    case HbAngle::theta8:
      return m.theta7.query(cos_theta);
    default:
      return m.theta1.query(cos_theta);
  }
}

double hb_energy(const trajectory::Topology& topology, const trajectory::Frame& frame, std::int32_t p,
                 std::int32_t q, const PairingSettings& settings) {
  const int tp = topology.base_type[p], tq = topology.base_type[q];
  if (p == q || !complementary(tp, tq) || topology.backbone_neighbours(p, q)) return 0.0;
  return hb_energy_geometry(frame.r[p], frame.a1[p], frame.a3[p], frame.r[q], frame.a1[q], frame.a3[q],
                            frame.box, hb_well_depth(settings, tp, tq));
}

}  // namespace synopset::analysis
