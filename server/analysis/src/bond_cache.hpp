// Private: the SynopBond cache file (SPEC §3 "Caches"). Binary, native byte order:
//   magic "SYNBOND1", u32 version, u32 narrow, u64 key, u64 strands, u64 frames, u64 head_hash,
//   u64 last_hash, u64 steps_hash, then frames x strands bonded, correct, inter (u16 when narrow, else u32).
// head_hash / last_hash hash the bytes of the trajectory's first / last cached frame; steps_hash the
// steps of all cached frames. The cache is valid while these still match the trajectory.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "count_store.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis::detail {

struct CacheHeader {
  std::uint64_t key = 0, strands = 0, frames = 0, head_hash = 0, last_hash = 0, steps_hash = 0;
  bool narrow = false;
};

/// Hash of the bytes of frame `frame` of the store's file; false when it cannot be read.
bool frame_bytes_hash(const trajectory::TrajectoryStore& store, std::size_t frame, std::uint64_t& out);
/// Hash of the steps of frames [0, frames).
std::uint64_t steps_hash(const trajectory::TrajectoryStore& store, std::size_t frames);

/// Loads a valid cache into `counts` (frames marked done) and returns the frame count loaded; 0 and a
/// reason in `why` when the file is missing, of another key, or stale.
std::size_t load_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                            const trajectory::TrajectoryStore& store, CountStore& counts, std::string& why);

/// Writes frames [0, frames) (all done) atomically (temporary file + rename). False on I/O failure.
bool save_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                     const trajectory::TrajectoryStore& store, const CountStore& counts, std::size_t frames);

}  // namespace synopset::analysis::detail
