#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <shared_mutex>
#include <string>
#include <vector>

#include "synopset/trajectory/frame.hpp"

namespace synopset::trajectory {

/// How a store is opened.
struct StoreOptions {
  /// Where the index cache lives; empty: beside the trajectory when writable, else
  /// $XDG_CACHE_HOME/synopset (default ~/.cache/synopset).
  std::filesystem::path cache_dir;
  bool use_cache = true;
  int threads = 0;  ///< indexing threads; 0 = all cores
  /// Called from the indexing thread with the fraction of bytes indexed so far (0..1).
  std::function<void(double fraction)> progress;
};

/// What a refresh() found.
struct RefreshResult {
  std::size_t new_frames = 0;  ///< complete frames added
  bool reindexed = false;      ///< the file shrank or was replaced: indexed again from the start
  std::string warning;         ///< e.g. an incomplete last frame; empty when none
};

/// A trajectory file: a frame index (byte offset and step of every complete frame) and frame access.
/// Memory does not grow with the file beyond the index (16 bytes a frame). read_frame and the getters
/// are safe to call from several threads; refresh() may run concurrently with them (it takes a
/// writer lock while it swaps in the new index).
class TrajectoryStore {
 public:
  /// Opens and indexes (or reuses a valid index cache). `nucleotides` is the topology's N: every frame
  /// must have that many rows. Throws ParseError for a file that is not a trajectory or disagrees with N.
  static std::unique_ptr<TrajectoryStore> open(const std::filesystem::path& path, std::size_t nucleotides,
                                               StoreOptions options = {});
  ~TrajectoryStore();
  TrajectoryStore(const TrajectoryStore&) = delete;
  TrajectoryStore& operator=(const TrajectoryStore&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::size_t nucleotides() const { return nucleotides_; }
  /// Number of complete frames.
  std::size_t frame_count() const;
  /// Step (`t`) of frame i.
  std::int64_t step(std::size_t frame) const;
  /// Column count of the first frame (9 or 15).
  int columns() const { return columns_; }
  /// Warning about the file's tail (incomplete last frame), empty when none.
  std::string tail_warning() const;
  /// Parses frame i into out (storage reused). Throws ParseError on malformed text or when the file
  /// changed under us (then call refresh()).
  void read_frame(std::size_t frame, Frame& out) const;
  /// Indexes frames appended since the last call; re-indexes from scratch when the file shrank or its
  /// indexed content changed.
  RefreshResult refresh();

 private:
  TrajectoryStore(std::filesystem::path path, std::size_t nucleotides, StoreOptions options);
  struct Index;
  std::filesystem::path path_;
  std::size_t nucleotides_;
  StoreOptions options_;
  int columns_ = 0;
  int fd_ = -1;
  mutable std::shared_mutex mutex_;
  std::unique_ptr<Index> index_;
};

}  // namespace synopset::trajectory
