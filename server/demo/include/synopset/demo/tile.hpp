#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace synopset::demo {

/// One nucleotide of an ideal B-DNA structure: position, a1 (backbone -> base) and a3 (base normal,
/// along the helix axis in the direction the strand's rows run), in oxDNA length units.
struct Nucleotide {
  glm::dvec3 r{0.0}, a1{0.0}, a3{0.0};
};

/// An origami-like rectangular tile: `helices` parallel B-DNA helices along x, stacked in y in the z = 0
/// plane, one scaffold strand rastering through them (helix 0 left to right, helix 1 back, ...) and
/// staples of two 16-bp domains that bridge helix pairs (0,1), (2,3), ... Strand 0 is the scaffold,
/// strands 1.. the staples. Rows of each strand run 3'->5' as in the classic topology format, so row
/// i+1 is the 5' neighbour of row i; every index is a global 0-based row index.
class Tile {
 public:
  static constexpr int kDomain = 16;         ///< base pairs per staple domain
  static constexpr double kRise = 0.39;      ///< oxDNA units per base pair along the axis
  static constexpr double kTwistDeg = 34.8;  ///< rotation per base pair
  static constexpr double kHelixSpacing = 2.5;

  /// A tile whose nucleotide count is as close to `target_nucleotides` as the layout allows (a multiple
  /// of 64, at least 64): size() says what it is.
  explicit Tile(std::size_t target_nucleotides);

  std::size_t size() const { return design_.size(); }
  int helices() const { return helices_; }
  int helix_bp() const { return helix_bp_; }
  /// Strand of each nucleotide (0 = scaffold) and the strands' first row and length.
  const std::vector<std::int32_t>& strand_of() const { return strand_of_; }
  const std::vector<std::pair<std::int32_t, std::int32_t>>& strands() const { return strands_; }
  /// Base letter per nucleotide (scaffold sequence pseudo-random but fixed, staples complementary).
  const std::vector<char>& bases() const { return bases_; }
  /// Design partner of each nucleotide (every scaffold base is paired with a staple base).
  const std::vector<std::int32_t>& partner() const { return partner_; }
  /// Ideal design geometry, centred on the origin.
  const std::vector<Nucleotide>& design() const { return design_; }
  /// Helix and base-pair position of each nucleotide, and +1 / -1 for the direction its rows run in x.
  struct Site {
    int helix = 0, bp = 0, dir = 1;
  };
  const std::vector<Site>& sites() const { return sites_; }
  /// Position of base pair `bp` on helix `h`'s axis (centred like design()).
  glm::dvec3 axis_point(int h, int bp) const;
  /// Radius of the design's bounding sphere about the origin.
  double bounding_radius() const { return radius_; }

 private:
  void add_strand(const std::vector<Site>& path);
  int helices_ = 0, helix_bp_ = 0;
  std::vector<std::int32_t> strand_of_, partner_;
  std::vector<std::pair<std::int32_t, std::int32_t>> strands_;
  std::vector<char> bases_;
  std::vector<Nucleotide> design_;
  std::vector<Site> sites_;
  double radius_ = 0;
};

}  // namespace synopset::demo
