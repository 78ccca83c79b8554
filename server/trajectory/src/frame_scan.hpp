#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "synopset/parallel/thread_budget.hpp"

namespace synopset::trajectory {

/// A `t = STEP` header found by the scan.
struct FrameMark {
  std::uint64_t offset = 0;  ///< byte offset of the header line's first character
  std::uint64_t line = 0;    ///< 1-based line number of the header line
  std::int64_t step = 0;
  bool step_ok = false;  ///< false when the step could not be read from the scan window: re-read it
};

/// What a scan of [begin, end) found.
struct ScanResult {
  std::vector<FrameMark> marks;  ///< in file order
  std::uint64_t end_line = 0;    ///< line number of the line that starts at `end` (or contains it)
};

/// Finds every line in [begin, end) that starts with `t =` (leading blanks and tabs allowed), in parts of
/// kScanPartBytes scanned on `budget` (the result does not depend on its size), each part reading with
/// large preads into its own buffer. `begin` must be a line start whose line number is `begin_line`. Line
/// ends are LF or CRLF. `progress(bytes_done)` is called from one scanning thread at a time. Throws
/// std::system_error when a read fails.
ScanResult scan_frames(int fd, std::uint64_t begin, std::uint64_t end, std::uint64_t begin_line,
                       parallel::ThreadBudget& budget,
                       const std::function<void(std::uint64_t bytes_done)>& progress);

/// Bytes of one part of scan_frames: below that, handing a part to another thread costs more than it saves.
inline constexpr std::uint64_t kScanPartBytes = std::uint64_t{32} << 20;

/// Reads exactly n bytes at offset; false when the file is shorter (or a read fails).
bool read_exact(int fd, std::uint64_t offset, char* buf, std::size_t n);

}  // namespace synopset::trajectory
