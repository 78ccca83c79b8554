// The oxDNA hydrogen-bonding term as oxDNA computes it: hbond.md's formulas, f4 from oxDNA's meshes.
#include <cmath>

#include <glm/geometric.hpp>

#include "hb_terms.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/unwrap.hpp"

namespace synopset::analysis {

namespace {

// The vectors as oxDNA holds them and the separation of the HB sites: what every E_HB is computed from.
struct PairGeometry {
  detail::Orientation p, q;
  glm::dvec3 r_hb;
};
PairGeometry pair_geometry(const glm::dvec3& r_p, const glm::dvec3& a1, const glm::dvec3& a3,
                           const glm::dvec3& r_q, const glm::dvec3& b1, const glm::dvec3& b3,
                           const glm::dvec3& box) {
  PairGeometry g{detail::oxdna_orientation(a1, a3), detail::oxdna_orientation(b1, b3), {}};
  g.r_hb = minimum_image(r_q - r_p, box) + detail::kHbSiteOffset * (g.q.a1 - g.p.a1);
  return g;
}

}  // namespace

double hb_energy_geometry(const glm::dvec3& r_p, const glm::dvec3& a1, const glm::dvec3& a3,
                          const glm::dvec3& r_q, const glm::dvec3& b1, const glm::dvec3& b3,
                          const glm::dvec3& box, double eps) {
  const PairGeometry g = pair_geometry(r_p, a1, a3, r_q, b1, b3, box);
  return detail::hb_energy_from_separation(g.r_hb, g.p.a1, g.p.a3, g.q.a1, g.q.a3, eps, detail::hb_meshes());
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

PairExclusion hb_exclusion(const trajectory::Topology& topology, std::int32_t p, std::int32_t q) {
  if (p == q) return PairExclusion::same_nucleotide;
  if (!complementary(topology.base_type[p], topology.base_type[q])) return PairExclusion::not_complementary;
  if (topology.backbone_neighbours(p, q)) return PairExclusion::backbone_neighbours;
  return PairExclusion::none;
}

double hb_energy(const trajectory::Topology& topology, const trajectory::Frame& frame, std::int32_t p,
                 std::int32_t q, const PairingSettings& settings) {
  if (hb_exclusion(topology, p, q) != PairExclusion::none) return 0.0;
  return hb_energy_geometry(frame.r[p], frame.a1[p], frame.a3[p], frame.r[q], frame.a1[q], frame.a3[q],
                            frame.box, hb_well_depth(settings, topology.base_type[p], topology.base_type[q]));
}

HbTerms hb_terms(const trajectory::Topology& topology, const trajectory::Frame& frame, std::int32_t p,
                 std::int32_t q, const PairingSettings& settings) {
  const PairGeometry g =
      pair_geometry(frame.r[p], frame.a1[p], frame.a3[p], frame.r[q], frame.a1[q], frame.a3[q], frame.box);
  const double eps = hb_well_depth(settings, topology.base_type[p], topology.base_type[q]);
  return detail::hb_terms_from_separation(g.r_hb, g.p.a1, g.p.a3, g.q.a1, g.q.a3, eps, detail::hb_meshes());
}

}  // namespace synopset::analysis
