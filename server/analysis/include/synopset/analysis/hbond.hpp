#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/analysis/model.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::analysis {

/// One base pair of a frame: nucleotides i < j (global 0-based indices) with E_HB(i, j) < -0.1.
struct Pair {
  std::int32_t i = 0;
  std::int32_t j = 0;
  double energy = 0.0;  ///< E_HB in oxDNA energy units (negative)
  friend bool operator==(const Pair& a, const Pair& b) { return a.i == b.i && a.j == b.j; }
};

/// The cut: a pair is bonded when E_HB < kHbCut.
inline constexpr double kHbCut = -0.1;

/// E_HB of a nucleotide with centre r_p, vectors a1, a3 and one with r_q, b1, b3 in a periodic box
/// (minimum image of r_q - r_p), for well depth eps; no base-type or neighbour check. As oxDNA computes
/// it: the vectors as oxDNA holds them after reading a file (normalised, a1 made orthogonal to a3),
/// hbond.md's f1 and each angular factor from oxDNA's mesh (hb_angular_factor), its float constants;
/// 0 where a cosine lies beyond a mesh end at which f4 vanishes (oxDNA: below 1e-12 there).
double hb_energy_geometry(const glm::dvec3& r_p, const glm::dvec3& a1, const glm::dvec3& a3,
                          const glm::dvec3& r_q, const glm::dvec3& b1, const glm::dvec3& b3,
                          const glm::dvec3& box, double eps);

/// The angles of the HB term's angular factors, named as in hbond.md's table.
enum class HbAngle { theta1, theta2, theta3, theta4, theta7, theta8 };

/// f4 of `angle` at cos(theta) = cos_theta as oxDNA evaluates it (hbond.md "How oxDNA really evaluates
/// f4"): its cubic Hermite mesh over cos(theta) (6 points for theta1-3, 250 for theta4, 12 for theta7-8),
/// the first mesh value below the mesh, the value at x_upp - FLT_EPSILON at or above it. Thread-safe.
double hb_angular_factor(HbAngle angle, double cos_theta);

/// Why E_HB(p, q) is 0 whatever the geometry (hbond.md "Rule"), or `none`.
enum class PairExclusion { none, same_nucleotide, not_complementary, backbone_neighbours };

/// The exclusion of nucleotides p and q (global indices < N): the same nucleotide, bases that do not add
/// up to 3, or p and q backbone neighbours.
PairExclusion hb_exclusion(const trajectory::Topology& topology, std::int32_t p, std::int32_t q);

/// E_HB of nucleotides p and q in `frame`: 0 when hb_exclusion is not `none`. p and q are global indices.
double hb_energy(const trajectory::Topology& topology, const trajectory::Frame& frame, std::int32_t p,
                 std::int32_t q, const PairingSettings& settings);

/// The factors of one pair's E_HB, evaluated by the code that decides pairing (the same cosines, f1 and f4
/// meshes as PairFinder and hb_energy).
struct HbTerms {
  double r_hb = 0.0;     ///< |r_hb|, the distance of the HB sites (minimum image), oxDNA length units
  double f1 = 0.0;       ///< the radial factor at r_hb, well depth included
  double theta[6] = {};  ///< the angles in radians, indexed by HbAngle (theta1, 2, 3, 4, 7, 8)
  double f4[6] = {};     ///< f4 of each angle as oxDNA's mesh gives it, indexed like theta
  /// E_HB = f1 * the six f4, except that it is 0 where a cosine lies at or beyond a mesh end at which f4
  /// vanishes (the product there is below 1e-12); equals hb_energy(...) exactly when hb_exclusion is `none`.
  double energy = 0.0;
};

/// The terms of p and q in `frame` (global indices), whatever hb_exclusion says (the well depth of the
/// two base types as hb_well_depth gives it).
HbTerms hb_terms(const trajectory::Topology& topology, const trajectory::Frame& frame, std::int32_t p,
                 std::int32_t q, const PairingSettings& settings);

/// True when bases of these types can pair (types add up to 3: A-T, G-C, custom types likewise).
inline bool complementary(int type_p, int type_q) {
  return type_p + type_q == 3;
}

/// Finds all pairs of a frame with a periodic cell list (minimum image, never all pairs). Keeps its
/// workspace between calls, so find_into allocates nothing once warmed up. Not thread-safe: use one per
/// thread. Throws AnalysisError when the topology has RNA strands (pairing of RNA is refused).
class PairFinder {
 public:
  PairFinder(const trajectory::Topology& topology, PairingSettings settings);
  ~PairFinder();
  PairFinder(PairFinder&&) noexcept;
  PairFinder& operator=(PairFinder&&) noexcept;

  /// Replaces `out` with the frame's pairs sorted by (i, j). The frame must have the topology's N rows.
  void find_into(const trajectory::Frame& frame, std::vector<Pair>& out);
  const PairingSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Allocating convenience: the frame's pairs sorted by (i, j).
std::vector<Pair> find_pairs(const trajectory::Topology& topology, const trajectory::Frame& frame,
                             const PairingSettings& settings = {});

/// Reference O(N^2) search (minimum image), for tests only.
std::vector<Pair> find_pairs_brute_force(const trajectory::Topology& topology, const trajectory::Frame& frame,
                                         const PairingSettings& settings = {});

}  // namespace synopset::analysis
