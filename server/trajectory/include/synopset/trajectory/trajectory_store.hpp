#pragma once
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <shared_mutex>
#include <string>
#include <vector>

#include "synopset/parallel/thread_budget.hpp"
#include "synopset/trajectory/frame.hpp"

namespace synopset::trajectory {

/// How a store is opened.
struct StoreOptions {
  /// Where the index cache lives; empty: beside the trajectory when writable, else
  /// $XDG_CACHE_HOME/synopset (default ~/.cache/synopset).
  std::filesystem::path cache_dir;
  bool use_cache = true;
  /// Where indexing and validate() run; shared with whoever else holds it (default: one worker per core).
  std::shared_ptr<parallel::ThreadBudget> budget = parallel::default_budget();
  /// Called from an indexing thread (never two calls at once) with the fraction of the bytes to index
  /// that are done (0..1); the last call of an indexing pass is 1.
  std::function<void(double fraction)> progress;
  /// open() indexes at most this many bytes beyond what a cache gives (0: the whole file), enough for at
  /// least one frame: a large cold file is playable at once, and refresh(max_bytes) indexes the rest in
  /// steps while its first frames are served (index_complete() says when it is done).
  std::uint64_t initial_index_bytes = 0;
};

/// What a refresh() found.
struct RefreshResult {
  std::size_t new_frames = 0;  ///< complete frames added
  bool reindexed = false;  ///< the file shrank, was replaced or its indexed content changed: indexed again
  std::string warning;     ///< e.g. an incomplete last frame, or why it re-indexed; empty when none
};

/// How the last open() or refresh() built its index (for tests and benchmarks).
struct IndexStats {
  bool cache_loaded = false;        ///< a valid index cache was used
  std::string cache_note;           ///< why the cache was not used (missing, stale, ...), empty when it was
  std::uint64_t bytes_scanned = 0;  ///< bytes scanned for frame headers in this pass
  std::uint64_t file_bytes = 0;     ///< file size seen by this pass
  double seconds = 0;               ///< wall time of the pass
};

/// A trajectory file, oxDNA text or zstd-compressed (oxDNA's `trajectory_compression` format or bare zstd
/// frames, one configuration per zstd frame; told by the first bytes, whatever the name): a frame index (byte
/// offset, line and step of every complete frame, 24 bytes a frame) and frame access by pread (no mapping: a
/// file that shrinks cannot fault, it only makes the read report an error). Memory does not grow with the
/// file beyond the index. read_frame and the getters are safe to call from several threads; refresh() may run
/// concurrently with them (it builds the new index aside and swaps it in under a writer lock). refresh()
/// itself is not reentrant.
class TrajectoryStore {
 public:
  /// Opens and indexes (or reuses a valid index cache and indexes only the tail). `nucleotides` is the
  /// topology's N: every frame must have that many rows. Throws ParseError for a file that is not a
  /// trajectory or disagrees with N.
  static std::unique_ptr<TrajectoryStore> open(const std::filesystem::path& path, std::size_t nucleotides,
                                               StoreOptions options = {});
  ~TrajectoryStore();
  TrajectoryStore(const TrajectoryStore&) = delete;
  TrajectoryStore& operator=(const TrajectoryStore&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::size_t nucleotides() const { return nucleotides_; }
  /// Number of complete frames.
  std::size_t frame_count() const;
  /// Step (`t`) of frame i. Throws std::out_of_range past the end.
  std::int64_t step(std::size_t frame) const;
  /// Column count of the first frame (9 or 15).
  int columns() const { return columns_; }
  /// Warning about the file's tail (incomplete last frame), empty when none.
  std::string tail_warning() const;
  /// Parses frame i into out (storage reused). Throws ParseError on malformed text or when the file
  /// changed under us (then call refresh()).
  void read_frame(std::size_t frame, Frame& out) const;
  /// The text of frame i exactly as the file holds it (`t = ` line to the last row, with its newlines);
  /// for a compressed file the decompressed configuration. Throws ParseError like read_frame.
  void read_frame_text(std::size_t frame, std::string& text) const;
  /// Indexes frames appended since the last call; re-indexes from scratch when the file shrank, was
  /// replaced (another inode at the path) or its indexed content changed. Throws ParseError when the new
  /// content is malformed (the old index stays in place). `before_reindex`, when set, is called on this
  /// thread just before a new index replaces the old one (after everything that can throw), so users
  /// of the old frames can stop first.
  /// `max_bytes` > 0 indexes at most that many bytes beyond the indexed end (at least one frame, unless
  /// the file ends first); the frame cut by the limit is not yet indexed, not incomplete. `scan`, when set,
  /// is the budget the new bytes are scanned on instead of the store's (called on its worker: serially
  /// there, so a step of a cold file waits on the disk without holding the store's workers).
  RefreshResult refresh(const std::function<void()>& before_reindex = {}, std::uint64_t max_bytes = 0,
                        parallel::ThreadBudget* scan = nullptr);
  /// True when the last open() or refresh() indexed up to the end of the file (false while a limited
  /// pass stopped short of it).
  bool index_complete() const;
  /// Size of the file seen by the last open() or refresh().
  std::uint64_t file_bytes() const;
  /// Incremented each time refresh() replaces the index with a new one (not when it only appends):
  /// frame numbers taken under another generation may name other content.
  std::uint64_t generation() const { return generation_.load(); }

  /// Byte range [begin, end) of frame i's text and the line number of its `t = ` line; for a compressed
  /// file the range of its zstd frame (compressed bytes) and line 0 (unknown).
  struct FrameSpan {
    std::uint64_t begin = 0, end = 0, line = 0;
  };
  FrameSpan frame_span(std::size_t frame) const;
  /// Bytes covered by complete frames (the end of the last complete frame).
  std::uint64_t indexed_bytes() const;
  /// How the last open() or refresh() went.
  IndexStats last_stats() const;
  /// Parses every frame (on the store's budget) and throws the ParseError of the first bad one. `progress`
  /// gets the fraction done, from one thread at a time.
  void validate(const std::function<void(double)>& progress = {}) const;
  /// True when the file holds more than one frame, text or compressed (reads only until the second
  /// frame starts); false when it cannot be read.
  static bool has_several_frames(const std::filesystem::path& file);
  /// The index cache file used for `trajectory` with these options (SPEC §3 "Caches").
  static std::filesystem::path cache_path(const std::filesystem::path& trajectory,
                                          const StoreOptions& options);
  /// The per-user cache directory (SPEC §3): $XDG_CACHE_HOME/synopset, else ~/.cache/synopset, else
  /// <temp>/synopset-cache. Used when no --cache-dir is given and the trajectory's directory is read-only.
  static std::filesystem::path user_cache_dir();

 private:
  TrajectoryStore(std::filesystem::path path, std::size_t nucleotides, StoreOptions options);
  struct Index;
  struct File;
  std::shared_ptr<File> file() const;
  /// Reads frame i's text; returns its span (line 0 for a compressed file).
  FrameSpan read_text(std::size_t frame, std::string& text) const;
  void build(bool allow_cache, RefreshResult& result, const std::function<void()>& before_reindex = {},
             std::uint64_t max_bytes = 0, parallel::ThreadBudget* scan = nullptr);
  std::filesystem::path path_;
  std::size_t nucleotides_;
  StoreOptions options_;
  int columns_ = 0;
  mutable std::shared_mutex mutex_;
  std::unique_ptr<Index> index_;
  std::shared_ptr<File> file_;
  IndexStats stats_;
  double last_save_s_ = 0;
  std::atomic<std::uint64_t> generation_{0};
};

}  // namespace synopset::trajectory
