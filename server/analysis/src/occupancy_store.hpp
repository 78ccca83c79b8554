// Private: the SynopBond table's per-nucleotide store (issue 22 item 4). For each chunk of chunk_frames()
// frames (the last one of a trajectory may be shorter) and each nucleotide, the frames it is correct and
// incorrect (u16 each: bonded = correct + incorrect). Chunks being filled, and chunks completed since the
// last cache save, are in memory; saved chunks are read on demand from the cache file, through a
// descriptor kept on the file as this table wrote or loaded it (a later save replaces the path, not the
// file behind the descriptor). Memory is therefore a few chunks of 4 bytes per nucleotide each, unless
// no cache can be written (then every chunk stays in memory: N / 1024 bytes a frame at 4096 frames a chunk).
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "synopset/analysis/occupancy.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/trajectory/hash.hpp"

namespace synopset::analysis::detail {

/// One chunk's counts.
struct ChunkCounts {
  std::uint32_t frames = 0;              ///< frames added
  std::vector<std::uint16_t> correct;    ///< per nucleotide
  std::vector<std::uint16_t> incorrect;  ///< per nucleotide
};

class OccupancyStore {
 public:
  /// chunk_frames in [1, 65535].
  OccupancyStore(std::size_t nucleotides, std::size_t chunk_frames);
  ~OccupancyStore();
  OccupancyStore(const OccupancyStore&) = delete;
  OccupancyStore& operator=(const OccupancyStore&) = delete;

  std::size_t nucleotides() const { return nucleotides_; }
  std::size_t chunk_frames() const { return chunk_frames_; }
  /// Bytes of one chunk in the cache file.
  std::size_t chunk_bytes() const { return 4 * nucleotides_; }

  /// Chunks held in memory now (being filled, or not saved to the cache file yet).
  std::size_t chunks_in_memory() const;
  /// Adds frame `frame`'s statuses (each frame once). Thread-safe.
  void add(std::size_t frame, const std::vector<Status>& status);
  /// Frames [0, result) the store holds exactly: its leading complete chunks, and all of [0, total)
  /// when the chunk that ends at `total` holds every one of its frames.
  std::size_t exact_prefix(std::size_t total) const;
  /// Whether chunk c holds exactly `frames` frames (chunk_frames(), or fewer for the chunk that ends
  /// the trajectory).
  bool has_chunk(std::size_t c, std::size_t frames) const;
  /// Chunk c's counts when has_chunk(c, frames); false otherwise or when the cache file cannot be read.
  bool read_chunk(std::size_t c, std::size_t frames, ChunkCounts& out) const;

  /// Writes the chunks of frames [0, frames) (frames <= exact_prefix(frames)), chunk after chunk, and
  /// feeds them to `hash`. False when a chunk is missing or cannot be read.
  bool write_chunks(std::ostream& out, std::size_t frames, trajectory::Hasher& hash) const;
  /// Checks the chunks of a cache file's frames [0, frames) at `offset` of `fd` against `hash` and each
  /// count against its chunk's frames; false with `why` when they do not fit. Reads chunk by chunk.
  bool check_file(int fd, std::uint64_t offset, std::size_t frames, std::uint64_t hash,
                  std::string& why) const;
  /// The file open at `fd` (taken over, closed on failure) now holds the chunks of frames [0, frames) at
  /// `offset`: whole chunks there leave memory and are read from it; a last partial chunk is loaded into
  /// memory when the store does not have it (a loaded cache), to be filled on. False (nothing changed)
  /// when that chunk cannot be read.
  bool use_file(int fd, std::uint64_t offset, std::size_t frames);

 private:
  bool read_from_file(std::size_t c, ChunkCounts& out) const;
  void advance_leading();
  std::size_t nucleotides_, chunk_frames_;
  mutable std::mutex mutex_;
  std::map<std::size_t, ChunkCounts> memory_;  // chunks being filled or not yet saved
  std::size_t leading_ = 0;                    // chunks [0, leading_) are complete
  int fd_ = -1;                                // the cache file holding whole chunks [0, file_chunks_)
  std::uint64_t offset_ = 0;
  std::size_t file_chunks_ = 0;
};

/// Counts frames [a, b) by reading them.
using FrameCounter = std::function<OccupancyCounts(std::size_t a, std::size_t b)>;

/// The counts over [from, to) (from < to <= total) from the store's whole chunks and `read` for the rest:
/// a chunk the store holds that lies at least half inside the range is taken whole less the frames
/// outside it, other parts of chunks are read. nullopt when that reads more than `max_read` frames.
/// Throws AnalysisError when a chunk cannot be read from the cache file, and what `read` throws.
std::optional<OccupancyCounts> range_occupancy(const OccupancyStore& store, std::size_t total,
                                               std::size_t from, std::size_t to, std::size_t max_read,
                                               const FrameCounter& read);

}  // namespace synopset::analysis::detail
