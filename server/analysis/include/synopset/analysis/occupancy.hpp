#pragma once
// Occupancy over a range of frames (issue 24): how often each nucleotide is paired, as oxView overlays
// and structure B-factors show it.
#include <cstddef>
#include <vector>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis {

/// Per nucleotide, fractions of the frames of a range, each in [0, 1].
struct Occupancy {
  std::vector<double> correct;  ///< bonded to its design partner (Status::correct)
  std::vector<double> bonded;   ///< in at least one pair (correct, incorrect or single_bonded)
};

/// The occupancy of every nucleotide over frames [from, to) of `store` (from < to <= frame count),
/// computed on the calling thread, one frame at a time. Throws trajectory::ParseError for a frame that
/// cannot be read and std::out_of_range for an empty or out-of-range [from, to).
Occupancy occupancy(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                    const Design& design, const PairingSettings& settings, std::size_t from, std::size_t to);

}  // namespace synopset::analysis
