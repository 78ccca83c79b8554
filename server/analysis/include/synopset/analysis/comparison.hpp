#pragma once
// Comparing runs (REST `compare`): SynopBond tables of runs with the same number of strands, strand by
// strand in index order, bucketed on one clock, with each run's correct-fraction milestones.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "synopset/analysis/bond_counts.hpp"

namespace synopset::analysis {

/// How runs are lined up: by simulation step (the first run's steps span the clock), or by the
/// fraction of each run played, (step - first_step) / (last_step - first_step), on [0, 1].
enum class CompareClock { step, fraction };

/// "step", "fraction".
std::string_view to_string(CompareClock clock);
/// The clock named `text`; nullopt for anything else.
std::optional<CompareClock> parse_compare_clock(std::string_view text);

/// The clock value of `step` in a run whose frames span [first_step, last_step] (fraction: 0 when the run
/// has one step).
double clock_value(CompareClock clock, std::int64_t step, std::int64_t first_step, std::int64_t last_step);

/// The frame a run shows in lockstep with a master at clock value `master_clock` (the master's
/// clock_value): the last of its `frames` (>= 1) whose clock value is <= master_clock, so it holds its
/// last frame when it ends first, and its first frame before it begins. `step_of` gives a frame's step;
/// steps increase along a run. O(log frames).
std::size_t lockstep_frame(CompareClock clock, double master_clock, std::size_t frames,
                           const std::function<std::int64_t(std::size_t)>& step_of);

/// The percentages a milestone is reported for.
inline constexpr std::array<int, 3> kMilestonePercents = {25, 50, 75};

/// Which way a run's correct fraction went from its first frame to its last.
enum class RunDirection { assembly, disassembly, flat };

/// "assembly", "disassembly", "flat".
std::string_view to_string(RunDirection direction);

/// A run's milestones: per kMilestonePercents, the step at which its correct fraction
/// (BondCounts::correct_fraction_at) first reaches the percentage (assembly: it ends higher than it
/// starts) or first falls below it (disassembly: it ends lower); nullopt if never, and always for a flat
/// run or one without design partners.
struct Milestones {
  RunDirection direction = RunDirection::flat;
  std::array<std::optional<std::int64_t>, kMilestonePercents.size()> steps{};
};

/// The milestones of one run.
Milestones find_milestones(const BondCounts& run);

/// One run's frames inside a bucket: those whose clock value lies in it.
struct BucketRun {
  std::size_t frame_from = 0;   ///< first frame counted
  std::size_t frame_to = 0;     ///< one past the last frame counted
  std::size_t frames = 0;       ///< frames counted (0: the run has none here; the means are then empty)
  std::vector<double> bonded;   ///< per strand: mean bonded nucleotides / strand length
  std::vector<double> correct;  ///< per strand: mean correct nucleotides / strand length
};

/// One slice of the clock, [clock_from, clock_to) (the last closed).
struct ComparisonBucket {
  double clock_from = 0.0, clock_to = 0.0;
  std::vector<BucketRun> runs;  ///< per run, in the order given
  /// Per run after the first, per strand: its bonded fraction minus the first run's; empty when either
  /// has no frames here.
  std::vector<std::vector<double>> diff;
};

/// Runs lined up on one clock.
struct Comparison {
  CompareClock clock = CompareClock::step;
  double clock_from = 0.0, clock_to = 0.0;  ///< the span bucketed: the first run's (step), [0, 1] (fraction)
  std::vector<ComparisonBucket> buckets;
  std::vector<Milestones> milestones;  ///< per run
};

/// Compares `runs` (at least one, each with the first's strand count and at least one frame): `buckets`
/// (>= 1) slices of equal clock width over the span (one when the span is a single point). Frames of
/// other runs outside the span are left out. Pure; the runs are only read.
Comparison compare_runs(const std::vector<const BondCounts*>& runs, CompareClock clock, std::size_t buckets);

}  // namespace synopset::analysis
