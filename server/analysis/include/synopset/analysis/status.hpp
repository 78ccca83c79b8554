#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::analysis {

/// A nucleotide's state in a frame (SPEC §3, after SynopFrame).
enum class Status : std::uint8_t {
  correct,        ///< bonded, and its partner (lowest-energy pair) is its design partner
  incorrect,      ///< bonded, but not to its design partner
  unbonded,       ///< has a design partner, not bonded
  single,         ///< no design partner, not bonded
  single_bonded,  ///< no design partner, but bonded (drawn as incorrect)
};

/// "correct", "incorrect", "unbonded", "single", "single_bonded".
std::string_view to_string(Status status);

/// SynopFrame's code of a status (its status files, oxView overlays): 2 correct, -2 incorrect,
/// -1 single_bonded, 1 single, 0 unbonded.
int synopframe_code(Status status);

/// Per-strand counts of one frame (vectors indexed by 0-based strand).
struct StrandCounts {
  std::vector<std::uint32_t> bonded;   ///< nucleotides in at least one pair
  std::vector<std::uint32_t> correct;  ///< nucleotides with Status::correct
  /// nucleotides in a pair with a nucleotide of another strand; 0 = the strand is fully detached
  std::vector<std::uint32_t> inter;
};

/// Each nucleotide's partner for its status: the other member of its lowest-energy pair, -1 if none.
/// `out` is resized to N.
void lowest_energy_partners_into(std::size_t nucleotides, const std::vector<Pair>& pairs,
                                 std::vector<std::int32_t>& out);

/// Status of every nucleotide from a frame's pairs (a misbond counts for both nucleotides, whichever
/// index is lower). `partner_scratch` is workspace. Allocation-free once the vectors have size N.
void compute_status_into(const trajectory::Topology& topology, const Design& design,
                         const std::vector<Pair>& pairs, std::vector<Status>& out,
                         std::vector<std::int32_t>& partner_scratch);
/// Allocating convenience for compute_status_into.
std::vector<Status> compute_status(const trajectory::Topology& topology, const Design& design,
                                   const std::vector<Pair>& pairs);

/// Per-strand bonded / correct / inter-strand counts from statuses and pairs.
void count_strands_into(const trajectory::Topology& topology, const std::vector<Status>& status,
                        const std::vector<Pair>& pairs, StrandCounts& out);

/// A frame's base pairs counted as the oxDNA analysis tools' `bond_analysis` counts them: each pair (i < j,
/// as oxDNA's hb_list gives it) whose lower index i is the lower member of a design pair, once; correct
/// when j is i's design partner, incorrect otherwise. Other pairs are not counted (the tool keys its
/// design by the first column of a pairs file, which SynopSet reads in either order as lower index first).
/// Unlike count_strands_into, a misbond counts once, not once per nucleotide.
struct DesignPairCounts {
  std::uint32_t total = 0;      ///< correct + incorrect
  std::uint32_t correct = 0;    ///< pairs that are design pairs
  std::uint32_t incorrect = 0;  ///< pairs whose lower index has a design partner other than j
};

/// bond_analysis's counts of one frame's pairs (i < j) against `design`.
DesignPairCounts count_design_pairs(const Design& design, const std::vector<Pair>& pairs);

/// Everything the REST endpoint frames/{n}/bonds reports for one frame.
struct FrameBonds {
  std::int64_t frame = 0;
  std::int64_t step = 0;
  std::vector<Pair> pairs;     ///< sorted by (i, j)
  std::vector<Status> status;  ///< per nucleotide
  StrandCounts strands;
};

/// Computes pairs, statuses and strand counts of one frame.
FrameBonds analyse_frame(const trajectory::Topology& topology, const Design& design,
                         const trajectory::Frame& frame, std::int64_t frame_index,
                         const PairingSettings& settings = {});

}  // namespace synopset::analysis
