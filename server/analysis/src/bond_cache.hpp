// Private: the SynopBond cache file (SPEC §3 "Caches"). Binary, native byte order:
//   magic "SYNBOND1", u32 version (4), u32 narrow, u64 key, u64 strands, u64 frames, u64 head_hash,
//   u64 last_hash, u64 steps_hash, u64 payload_hash, u64 nucleotides, u64 chunk_frames, u64 chunks_hash
//   (96 bytes), then frames x strands bonded, correct, inter (u16 when narrow, else u32), then the
//   per-nucleotide store: for each chunk of chunk_frames frames (the last one may be shorter), u16
//   correct[nucleotides] and u16 incorrect[nucleotides] (occupancy_store.hpp).
// head_hash / last_hash hash the bytes of the trajectory's first / last cached frame as they were
// counted; steps_hash the steps of all cached frames; payload_hash the per-strand count bytes,
// chunks_hash the chunks (one hasher call per chunk). The cache is valid while these still match the
// trajectory and its payload, no count exceeds its strand's length and no nucleotide is counted in more
// frames than its chunk has.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "count_store.hpp"
#include "occupancy_store.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis::detail {

struct CacheHeader {
  std::uint64_t key = 0, strands = 0, frames = 0, head_hash = 0, last_hash = 0, steps_hash = 0;
  std::uint64_t payload_hash = 0, nucleotides = 0, chunk_frames = 0, chunks_hash = 0;
  bool narrow = false;
};

/// What load_bond_cache found.
struct CacheLoad {
  std::size_t frames = 0;  ///< frames loaded (0: nothing usable)
  std::string why;         ///< why nothing was loaded
  bool corrupt = false;    ///< the file is damaged (checksum, counts, truncation), not merely stale
  std::uint64_t head_hash = 0, last_hash = 0;  ///< of the first and last frames loaded
};

/// Hash of the bytes of frame `frame` of the store's file; false when it cannot be read or the store
/// has no such frame (any more). Never throws.
bool frame_bytes_hash(const trajectory::TrajectoryStore& store, std::size_t frame, std::uint64_t& out);
/// Hash of the steps of frames [0, frames). Throws std::out_of_range past the store's end.
std::uint64_t steps_hash(const trajectory::TrajectoryStore& store, std::size_t frames);

/// Loads a valid cache into `counts` (frames marked done) and `occupancy` (which keeps the file open to
/// read its chunks). Nothing is loaded when the file is missing, of another version, key or chunk size,
/// stale, or damaged (a checksum, a count above its strand's length in `strand_lengths` or above its
/// chunk's frames). Never throws.
CacheLoad load_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                          const trajectory::TrajectoryStore& store,
                          const std::vector<std::uint32_t>& strand_lengths, CountStore& counts,
                          OccupancyStore& occupancy);

/// Writes frames [0, frames) (all done, and held exactly by `occupancy`, which then reads its saved
/// chunks from the new file) atomically (temporary file + rename), labelled with `head_hash`
/// and `last_hash`: the frame_bytes_hash of frames 0 and frames - 1 taken when they were counted (not
/// now: the file may have been rewritten since). False on I/O failure, when the store no longer has
/// those frames, or when its generation() is no longer `generation` (the counts would be filed against
/// other content). Never throws.
bool save_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                     const trajectory::TrajectoryStore& store, std::uint64_t generation,
                     const CountStore& counts, OccupancyStore& occupancy, std::size_t frames,
                     std::uint64_t head_hash, std::uint64_t last_hash) noexcept;

}  // namespace synopset::analysis::detail
