#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace synopset::trajectory {

/// How a trajectory file is stored: oxDNA text, or zstd frames of one configuration each (zstd_frames.hpp).
enum class Encoding : std::uint8_t { kText = 0, kZstd = 1 };

/// The index of the complete frames of a trajectory. offsets and lines have one more entry than steps
/// once a frame is indexed: offsets[frames()] is the end of the last complete frame.
struct FrameIndex {
  /// byte offset of each frame's `t = ` line (kZstd: of its zstd frame, a compressed offset)
  std::vector<std::uint64_t> offsets;
  std::vector<std::uint64_t> lines;  ///< 1-based line number of each frame's `t = ` line (kZstd: 0, unknown)
  std::vector<std::int64_t> steps;
  std::uint64_t head_hash = 0;  ///< hash of the first head_bytes() bytes
  std::uint64_t last_hash = 0;  ///< hash of (a sample of) the last complete frame
  Encoding encoding = Encoding::kText;

  std::size_t frames() const { return steps.size(); }
  std::uint64_t end() const { return offsets.empty() ? 0 : offsets.back(); }
  std::uint64_t end_line() const { return lines.empty() ? 1 : lines.back(); }
  std::uint64_t head_bytes() const;
};

/// Hashes of the head and of the last complete frame as they are in the file now; false when the file
/// is too short to read them.
bool content_hashes(int fd, const FrameIndex& index, std::uint64_t& head, std::uint64_t& last);

/// Reads a cache file written by save_index_cache; false (and why) when it is missing or not usable
/// for this many nucleotides. The cache records the encoding (text and zstd caches differ in magic).
bool load_index_cache(const std::filesystem::path& file, std::uint64_t nucleotides, FrameIndex& out,
                      std::string& why);
/// Writes the cache atomically (temporary file + rename); false when it cannot be written.
bool save_index_cache(const std::filesystem::path& file, std::uint64_t nucleotides, const FrameIndex& index);

}  // namespace synopset::trajectory
