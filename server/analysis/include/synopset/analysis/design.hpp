#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis {

/// The target pairing (SPEC §2): each nucleotide's designed partner, or -1 when it has none.
struct Design {
  std::vector<std::int32_t> partner;  ///< per nucleotide (global index), -1: no design partner
  /// Where the design came from: "pairs-file", "dance", "configuration" or "inferred:frame N".
  std::string source;

  /// Designed pairs (i < j), sorted.
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs() const;
  /// Number of nucleotides of each strand (0-based strand index) that have a design partner.
  std::vector<std::uint32_t> designed_per_strand(const trajectory::Topology& topology) const;
};

/// Builds a design from pairs (each nucleotide in at most one pair; indices < N). `file` and the
/// 1-based `lines` (parallel to pairs, may be empty) only name errors. Throws AnalysisError.
Design design_from_pairs(const trajectory::Topology& topology,
                         const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs, std::string source,
                         const std::string& file = {}, const std::vector<std::size_t>& lines = {});

/// Builds a design from a frame's pairs: each nucleotide's lowest-energy pair, kept when it is also its
/// partner's lowest-energy pair.
Design design_from_frame(const trajectory::Topology& topology, const std::vector<Pair>& pairs,
                         std::string source);

/// Reads a design file and recognises its kind from the content: a SynopSet `.dance` file (has a
/// `## Target_bonding_configuration` section: `S.1.k<TAB>S.1.k`, S 1-based strand, k 0-based index in
/// the strand in topology order) -> "dance"; a configuration (first line `t = STEP`, one frame) ->
/// pairs computed with `settings` -> "configuration"; otherwise a pairs file (`i j` per line, 0-based
/// global; blank lines and `#` comments allowed) -> "pairs-file". Throws AnalysisError or
/// trajectory::ParseError with "file:line: message".
Design load_design(const std::filesystem::path& path, const trajectory::Topology& topology,
                   const PairingSettings& settings = {});

/// Fallback design: the frame with the most pairs among the first and the last 1 % of frames (at most
/// 10 of each; ties: the earliest). source = "inferred:frame N" (N 0-based).
Design infer_design(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                    const PairingSettings& settings = {});

/// The frames infer_design compares: the first and the last 1 % of `frames` (at most 10 each), ascending.
std::vector<std::size_t> design_candidate_frames(std::size_t frames);

/// The trajectory frame that stands for the design's structure when no design configuration is given
/// (the dataset's world frame and generated layouts, issue 18): the inferred design's own frame, else
/// the candidate of design_candidate_frames with the most designed pairs formed (an assembly run's
/// last frames, a disassembly run's first).
std::size_t structure_frame(const Design& design, const trajectory::TrajectoryStore& store,
                            const trajectory::Topology& topology, const PairingSettings& settings = {});

}  // namespace synopset::analysis
