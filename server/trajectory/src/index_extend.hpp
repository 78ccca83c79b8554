#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "frame_index.hpp"
#include "synopset/parallel/thread_budget.hpp"

namespace synopset::trajectory {

/// What indexing the bytes after the last complete frame found.
struct TailIndex {
  FrameIndex added;     ///< new complete frames (offsets/lines have one extra entry: the new end)
  std::string warning;  ///< incomplete last frame, empty when none
  std::uint64_t scanned = 0;
  Encoding encoding = Encoding::kText;  ///< of the file, told by its first bytes
};

/// Indexes [index.end(), size) of the open file; a zstd file (told by its first bytes) goes to
/// index_zstd_tail (zstd_frames.hpp). Text: finds frame headers, checks every new frame has enough
/// lines for `nucleotides` rows, and parses the last one to tell whether it is complete (an incomplete
/// last frame is left out and reported in `warning`). Scans and decodes on `budget`. Throws ParseError
/// (file:line: frame K: ...) for malformed input.
TailIndex index_tail(int fd, const std::string& file, const FrameIndex& index, std::uint64_t size,
                     std::size_t nucleotides, parallel::ThreadBudget& budget,
                     const std::function<void(double)>& progress);

}  // namespace synopset::trajectory
