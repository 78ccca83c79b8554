#pragma once
// Private to the app: the files of `synopset bonds` for other tools: the design (--design-out) and the
// per-frame files (--pairs-out, --bond-analysis, --synopframe), written in one streamed pass over the
// trajectory.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "synopset/parallel/thread_budget.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::app {

/// One output of the pass: given every frame's pairs in frame order, then finish() once.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Frame `index` (0-based) with step `step` and its pairs (i < j, sorted).
  virtual void frame(std::size_t index, std::int64_t step, const std::vector<analysis::Pair>& pairs) = 0;
  /// Completes the file; throws AnalysisError ("FILE:0: ...") when it cannot be written.
  virtual void finish() = 0;
};

/// Where a bond file's data came from (the `meta` object of the bond_analysis JSON).
struct BondFileMeta {
  std::string topology, trajectory, design_source;
  analysis::Model model = analysis::Model::oxdna2;
  std::size_t frames = 0;
  std::int64_t first_step = 0, last_step = 0;
};

/// `--pairs-out F`: per frame `# step N`, then `i j` lines (i < j, global 0-based).
std::unique_ptr<FrameSink> pairs_out_sink(const std::filesystem::path& path);
/// `--bond-analysis F`: the JSON of the oxDNA analysis tools' `bond_analysis -d`: `total_bonds`,
/// `correct_bonds`, `incorrect_bonds` (one number per frame, analysis::count_design_pairs), plus `meta`.
/// Memory stays bounded: the second and third arrays are spooled to temporary files.
std::unique_ptr<FrameSink> bond_analysis_sink(const std::filesystem::path& path,
                                              const analysis::Design& design, BondFileMeta meta);
/// `--synopframe F`: SynopFrame's status trajectory: per frame `t = STEP`, then one line per nucleotide in
/// topology order with its analysis::synopframe_code, followed by the partner's index for `2` (correct:
/// the lowest-energy partner, which is the design partner).
std::unique_ptr<FrameSink> synopframe_sink(const std::filesystem::path& path,
                                           const trajectory::Topology& topology,
                                           const analysis::Design& design);

/// `--design-out F`: the design as a pairs file, one `i j` line per designed pair, lower index first, sorted
/// (what the analysis tools' bond_analysis expects: it keys its design by the first column). Throws
/// AnalysisError ("FILE:0: ...").
void write_design_pairs(const std::filesystem::path& path, const analysis::Design& design);

/// Reads every frame of `store`, finds its pairs on the budget's workers (blocks of frames, bounded
/// memory) and hands them to every sink in frame order, then finishes the sinks. `progress` (may be
/// empty) is called on the calling thread after each block. Throws ParseError / AnalysisError.
void write_frame_files(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                       const analysis::PairingSettings& settings, parallel::ThreadBudget& budget,
                       const std::vector<std::unique_ptr<FrameSink>>& sinks,
                       const std::function<void(const analysis::BondProgress&)>& progress);

}  // namespace synopset::app
