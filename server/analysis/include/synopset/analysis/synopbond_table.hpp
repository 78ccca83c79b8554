#pragma once
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "synopset/analysis/bond_counts.hpp"
#include "synopset/analysis/design.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/analysis/occupancy.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/parallel/thread_budget.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis {

/// Progress of the background computation.
struct BondProgress {
  std::size_t done = 0;            ///< frames computed (loaded from cache included)
  std::size_t total = 0;           ///< frames known (the store's count at the last update())
  double fraction = 0.0;           ///< done / total (1 when total is 0)
  double frames_per_second = 0.0;  ///< computing rate since start() (cache loads excluded)
  double eta_s = 0.0;              ///< seconds to completion at that rate (0 when complete)
  bool complete = false;
  std::string error;  ///< non-empty when the computation stopped on an error (e.g. a ParseError)
};

/// How a table is computed.
struct BondTableOptions {
  PairingSettings settings;
  /// Where the frames are computed (default: one worker per core): batches of frames as tasks, at most
  /// budget->threads() of this table's at once, taking turns with everyone else's tasks on the budget.
  std::shared_ptr<parallel::ThreadBudget> budget = parallel::default_budget();
  /// Cache directory; empty: beside the trajectory when writable, else $XDG_CACHE_HOME/synopset
  /// (default ~/.cache/synopset).
  std::filesystem::path cache_dir;
  bool use_cache = true;
  /// Frames per chunk of the per-nucleotide store (1 to 65535; tests use small ones). Part of the cache.
  std::size_t occupancy_chunk_frames = 4096;
  /// Called from a background thread about 5 times a second while computing and once on completion
  /// or error. Must not call back into the table's start/stop/update.
  std::function<void(const BondProgress&)> progress;
};

/// Per-strand aggregate over a range of computed frames (REST `synopbond` bucket).
struct BondBucket {
  std::size_t frame_from = 0;             ///< first frame of the bucket
  std::size_t frame_to = 0;               ///< last frame of the bucket (inclusive)
  std::size_t frames_counted = 0;         ///< computed frames inside it (aggregates use only these)
  std::vector<double> mean_bonded;        ///< per strand, nucleotides
  std::vector<std::uint32_t> min_bonded;  ///< per strand
  std::vector<std::uint32_t> max_bonded;  ///< per strand
  std::vector<double> mean_correct;       ///< per strand, nucleotides
};

/// Per-strand statistics over a frame range (REST `stats`).
struct StrandStats {
  double mean_fraction = 0.0;  ///< mean bonded nucleotides / strand length
  double min_fraction = 0.0;
  double max_fraction = 0.0;
  double mean_correct_fraction = 0.0;  ///< mean correct / strand length
  /// First frame in the range where the strand has no pair with another strand; -1 when none.
  std::int64_t first_fully_detached = -1;
  std::size_t frames_counted = 0;
};

/// The SynopBond table (SPEC §3): for every frame, per strand, bonded, correct and inter-strand-bonded
/// nucleotide counts, and per nucleotide the frames correct and incorrect in each chunk of
/// `occupancy_chunk_frames` frames (occupancy()). Computed in the background on the options' budget (a
/// coarse evenly spaced preview pass first, then every frame in order; the in-order pass reads the
/// preview's frames again for the per-nucleotide store), cached in a file keyed by a hash of topology,
/// design and settings, validated against the trajectory (head checksum, steps, last cached frame), and
/// extended when the trajectory grows (update()). All const queries are thread-safe and may run while
/// computing; they see only computed frames. The store and topology must outlive the table.
class SynopBondTable {
 public:
  /// Loads a valid cache (no computing yet). Throws AnalysisError when the design does not fit.
  SynopBondTable(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                 Design design, BondTableOptions options = {});
  /// Stops the workers and saves the computed prefix to the cache. Never throws; saves nothing when the
  /// store was re-indexed (or shrank) since the table was made.
  ~SynopBondTable();
  SynopBondTable(const SynopBondTable&) = delete;
  SynopBondTable& operator=(const SynopBondTable&) = delete;

  /// Starts (or resumes) the background computation of all frames not yet computed. Returns at once.
  void start();
  /// Takes in frames appended to the store since the last call (call after store.refresh()) and computes
  /// them in the background if started. After a refresh that re-indexed the file, make a new table.
  void update();
  /// Blocks until every known frame is computed, an error stopped the work, or the timeout passes.
  /// Returns true when complete.
  bool wait(std::chrono::milliseconds timeout = std::chrono::milliseconds::max());
  /// Stops the background work: returns once no batch of this table runs any more (computed frames stay;
  /// start() resumes). Tasks still queued on the budget then end at once.
  void stop();
  /// stop(), and the cache is no longer written (for a table whose frames may no longer match the file).
  void abandon();
  /// start() + wait(); rethrows a computing error as AnalysisError.
  void run();

  BondProgress progress() const;
  std::size_t frames_total() const;
  std::size_t frames_done() const;
  bool complete() const;
  const Design& design() const { return design_; }
  /// The trajectory the table counts (its steps label the rows).
  const trajectory::TrajectoryStore& store() const { return store_; }
  const PairingSettings& settings() const { return options_.settings; }
  std::size_t strand_count() const { return strand_lengths_.size(); }
  const std::vector<std::uint32_t>& strand_lengths() const { return strand_lengths_; }
  const std::vector<std::uint32_t>& designed_per_strand() const { return designed_; }
  /// The cache file used (empty when caching is off).
  const std::filesystem::path& cache_path() const { return cache_path_; }
  /// Frames taken from the cache when the table was made.
  std::size_t frames_from_cache() const { return frames_from_cache_; }
  /// Non-empty when a cache file was found damaged (payload checksum, a count above its strand's
  /// length, wrong length): names the file and why; the table is then recomputed and the cache rewritten.
  const std::string& cache_warning() const { return cache_warning_; }

  /// Whether frame f is computed.
  bool frame_done(std::size_t frame) const;
  /// Counts of frame f; false (out untouched) when it is not computed yet.
  bool counts(std::size_t frame, StrandCounts& out) const;
  /// Buckets [from, from+stride), ... covering [from, to) (to clipped to frames_total()); stride >= 1.
  std::vector<BondBucket> range(std::size_t from, std::size_t to, std::size_t stride) const;
  /// `columns` buckets of near-equal width covering [from, to) (fewer when the range is shorter).
  std::vector<BondBucket> columns(std::size_t from, std::size_t to, std::size_t columns) const;
  /// Per-strand statistics over [from, to).
  std::vector<StrandStats> stats(std::size_t from, std::size_t to) const;
  /// Copy of the computed prefix (frames 0 .. n-1 where all are computed), for find_events.
  BondCounts snapshot() const;
  /// Per nucleotide, the frames of [from, to) (from < to <= frames_total()) correct and incorrect: whole
  /// chunks from the per-nucleotide store (memory or the cache file), exact for any range by reading
  /// the frames of at most two partial chunks (at most half a chunk each: a chunk that is mostly inside
  /// the range is taken less the frames outside it) and of chunks not computed yet, on the calling
  /// thread and the options' budget. nullopt when that would read more than `max_read` frames. Throws
  /// std::out_of_range for a bad range, trajectory::ParseError for a frame that cannot be read and
  /// AnalysisError when the cache file cannot be read.
  std::optional<OccupancyCounts> occupancy(std::size_t from, std::size_t to, std::size_t max_read) const;
  /// Chunks of the per-nucleotide store in memory (4 bytes per nucleotide each): those being filled and
  /// those not in the cache file yet; saved chunks are read from the file.
  std::size_t occupancy_chunks_in_memory() const;

 private:
  struct State;
  void load_cache();
  struct Scratch;
  void post_tasks();
  static void run_task(SynopBondTable* table, State& state, std::uint64_t epoch);
  bool compute(const std::vector<std::size_t>& batch, bool in_order, Scratch& scratch);
  void report(bool force);
  bool save(std::size_t prefix);
  const trajectory::TrajectoryStore& store_;
  const trajectory::Topology& topology_;
  Design design_;
  BondTableOptions options_;
  std::vector<std::uint32_t> strand_lengths_;
  std::vector<std::uint32_t> designed_;
  std::filesystem::path cache_path_;
  std::size_t frames_from_cache_ = 0;
  std::string cache_warning_;
  std::uint64_t generation_ = 0;  // the store's generation() when the table was made
  bool abandoned_ = false;
  std::shared_ptr<State> state_;  // shared with the tasks still queued on the budget
};

}  // namespace synopset::analysis
