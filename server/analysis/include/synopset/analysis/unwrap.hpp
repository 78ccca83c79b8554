#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::analysis {

/// Minimum image of a displacement d in a periodic box (each component in [-L/2, L/2]).
glm::dvec3 minimum_image(const glm::dvec3& d, const glm::dvec3& box);

/// Along each strand (file order), places every nucleotide at the minimum image of its predecessor, so
/// no strand is cut by the box. The strand's first nucleotide keeps its position. Only r changes.
void make_strands_whole(const trajectory::Topology& topology, trajectory::Frame& frame);

/// Centre (mean r) of each strand, into out (resized to the strand count).
void strand_centres_into(const trajectory::Topology& topology, const trajectory::Frame& frame,
                         std::vector<glm::dvec3>& out);

/// Unwraps `frame` against an earlier (or later) neighbour frame already unwrapped, given that frame's
/// strand centres: makes strands whole, then shifts each strand by whole box lengths so that its centre
/// is at the minimum image of the reference centre. `centres` receives the new strand centres.
void unwrap_against(const trajectory::Topology& topology, const std::vector<glm::dvec3>& reference_centres,
                    trajectory::Frame& frame, std::vector<glm::dvec3>& centres);

/// Unwraps frames given in time order (SPEC §3): per strand through time (undo box-length jumps of the
/// strand's centre) and along the strand. The first frame after construction or reset() is only made
/// whole. Not thread-safe.
class Unwrapper {
 public:
  explicit Unwrapper(const trajectory::Topology& topology) : topology_(topology) {}
  /// Forgets the previous frame.
  void reset() { have_previous_ = false; }
  /// Unwraps `frame` in place (r only) relative to the previous frame passed here.
  void next(trajectory::Frame& frame);
  /// Strand centres of the last frame passed to next().
  const std::vector<glm::dvec3>& centres() const { return centres_; }

 private:
  const trajectory::Topology& topology_;
  bool have_previous_ = false;
  std::vector<glm::dvec3> centres_, scratch_;
};

}  // namespace synopset::analysis
