#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "synopset/trajectory/frame.hpp"

namespace synopset::trajectory {

/// Where a frame's text comes from, for error messages.
struct FrameSource {
  std::string file;            ///< file name shown in errors
  std::size_t first_line = 1;  ///< 1-based line number of the frame's `t = ` line
  std::int64_t index = 0;      ///< 0-based frame number
};

/// Parses one frame: `t = STEP`, `b = Lx Ly Lz`, an optional `E = ...` line, then `expected_n` rows of
/// 9 or 15 finite numbers (one column count for the whole frame). Blank lines and CR line ends are
/// accepted. Reuses `out`'s storage. Throws ParseError naming file:line, the frame and what was expected.
void parse_frame(std::string_view text, std::size_t expected_n, const FrameSource& source, Frame& out);

/// Parses only the `t = STEP` header line at the start of `text`; returns false when it is not one.
bool parse_step_line(std::string_view text, std::int64_t& step);

}  // namespace synopset::trajectory
