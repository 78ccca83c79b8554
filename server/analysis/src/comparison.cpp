#include "synopset/analysis/comparison.hpp"

#include <algorithm>
#include <cassert>

namespace synopset::analysis {
namespace {

// Bucket edges: edge k = lo + (hi - lo) k / K, the last exactly hi; a single point gives one bucket.
std::vector<double> bucket_edges(double lo, double hi, std::size_t buckets) {
  const std::size_t k_count = hi > lo ? buckets : 1;
  std::vector<double> edges(k_count + 1);
  for (std::size_t k = 0; k <= k_count; ++k)
    edges[k] = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(k_count);
  edges.back() = hi;
  return edges;
}

// The bucket holding clock value c, or -1 when c lies outside [edges.front(), edges.back()].
long bucket_of(const std::vector<double>& edges, double c) {
  if (c < edges.front() || c > edges.back()) return -1;
  const long k = static_cast<long>(std::upper_bound(edges.begin(), edges.end(), c) - edges.begin()) - 1;
  return std::min(k, static_cast<long>(edges.size()) - 2);
}

// Integer sums of one run's frames per bucket, turned into means afterwards.
struct RunSums {
  std::vector<std::size_t> first, last, count;
  std::vector<std::uint64_t> bonded, correct;  // buckets x strands
};

RunSums sum_run(const BondCounts& run, const std::vector<double>& edges, CompareClock clock) {
  const std::size_t k_count = edges.size() - 1, n = run.frames(), s_count = run.strands;
  RunSums sums{std::vector<std::size_t>(k_count, n), std::vector<std::size_t>(k_count, 0),
               std::vector<std::size_t>(k_count, 0), std::vector<std::uint64_t>(k_count * s_count, 0),
               std::vector<std::uint64_t>(k_count * s_count, 0)};
  for (std::size_t f = 0; f < n; ++f) {
    const long k = bucket_of(edges, clock_value(clock, run.steps[f], run.steps.front(), run.steps.back()));
    if (k < 0) continue;
    sums.first[k] = std::min(sums.first[k], f);
    sums.last[k] = std::max(sums.last[k], f);
    ++sums.count[k];
    for (std::size_t s = 0; s < s_count; ++s) {
      sums.bonded[k * s_count + s] += run.bonded_at(f, s);
      sums.correct[k * s_count + s] += run.correct_at(f, s);
    }
  }
  return sums;
}

BucketRun bucket_run(const BondCounts& run, const RunSums& sums, std::size_t k) {
  BucketRun out;
  out.frames = sums.count[k];
  if (out.frames == 0) return out;
  out.frame_from = sums.first[k];
  out.frame_to = sums.last[k] + 1;
  for (std::size_t s = 0; s < run.strands; ++s) {
    const double scale = static_cast<double>(out.frames) * std::max<std::uint32_t>(run.strand_lengths[s], 1);
    out.bonded.push_back(static_cast<double>(sums.bonded[k * run.strands + s]) / scale);
    out.correct.push_back(static_cast<double>(sums.correct[k * run.strands + s]) / scale);
  }
  return out;
}

std::vector<double> difference(const BucketRun& run, const BucketRun& first) {
  std::vector<double> d;
  if (run.frames == 0 || first.frames == 0) return d;
  for (std::size_t s = 0; s < run.bonded.size(); ++s) d.push_back(run.bonded[s] - first.bonded[s]);
  return d;
}

}  // namespace

std::string_view to_string(CompareClock clock) {
  return clock == CompareClock::fraction ? "fraction" : "step";
}

std::optional<CompareClock> parse_compare_clock(std::string_view text) {
  if (text == "step") return CompareClock::step;
  if (text == "fraction") return CompareClock::fraction;
  return std::nullopt;
}

double clock_value(CompareClock clock, std::int64_t step, std::int64_t first_step, std::int64_t last_step) {
  if (clock == CompareClock::step) return static_cast<double>(step);
  if (last_step == first_step) return 0.0;
  return static_cast<double>(step - first_step) / static_cast<double>(last_step - first_step);
}

std::size_t lockstep_frame(CompareClock clock, double master_clock, std::size_t frames,
                           const std::function<std::int64_t(std::size_t)>& step_of) {
  assert(frames > 0 && "lockstep_frame: a run without frames");
  const std::int64_t first = step_of(0), last = step_of(frames - 1);
  std::size_t lo = 0, hi = frames;  // the answer is the last frame of [lo, hi) with clock <= master_clock
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (clock_value(clock, step_of(mid), first, last) <= master_clock)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

std::string_view to_string(RunDirection direction) {
  switch (direction) {
    case RunDirection::assembly:
      return "assembly";
    case RunDirection::disassembly:
      return "disassembly";
    case RunDirection::flat:
      return "flat";
  }
  return "flat";
}

Milestones find_milestones(const BondCounts& run) {
  Milestones m;
  const std::size_t n = run.frames();
  if (n == 0 || run.designed_total() == 0) return m;
  const double start = run.correct_fraction_at(0), end = run.correct_fraction_at(n - 1);
  if (end == start) return m;
  m.direction = end > start ? RunDirection::assembly : RunDirection::disassembly;
  const bool rising = m.direction == RunDirection::assembly;
  for (std::size_t f = 0; f < n; ++f) {
    const double x = run.correct_fraction_at(f);
    for (std::size_t k = 0; k < kMilestonePercents.size(); ++k) {
      if (m.steps[k]) continue;
      const bool reached = BondCounts::fraction_reached(x, kMilestonePercents[k] / 100.0);
      if (reached == rising) m.steps[k] = run.steps[f];
    }
  }
  return m;
}

Comparison compare_runs(const std::vector<const BondCounts*>& runs, CompareClock clock, std::size_t buckets) {
  assert(!runs.empty() && runs.front()->frames() > 0 && buckets >= 1 && "compare_runs: bad input");
  Comparison out;
  out.clock = clock;
  const auto& master = runs.front()->steps;
  out.clock_from = clock == CompareClock::step ? static_cast<double>(master.front()) : 0.0;
  out.clock_to = clock == CompareClock::step ? static_cast<double>(master.back()) : 1.0;
  const auto edges = bucket_edges(out.clock_from, out.clock_to, buckets);
  std::vector<RunSums> sums;
  for (const auto* run : runs) {
    assert(run->strands == runs.front()->strands && run->frames() > 0 && "compare_runs: not comparable");
    sums.push_back(sum_run(*run, edges, clock));
    out.milestones.push_back(find_milestones(*run));
  }
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    ComparisonBucket b;
    b.clock_from = edges[k];
    b.clock_to = edges[k + 1];
    for (std::size_t r = 0; r < runs.size(); ++r) b.runs.push_back(bucket_run(*runs[r], sums[r], k));
    for (std::size_t r = 1; r < runs.size(); ++r) b.diff.push_back(difference(b.runs[r], b.runs[0]));
    out.buckets.push_back(std::move(b));
  }
  return out;
}

}  // namespace synopset::analysis
