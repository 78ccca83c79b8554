// libFuzzer harness: one trajectory frame. The first byte picks the expected nucleotide count (1..16),
// the rest is the frame text. Only ParseError may escape parse_frame; a parsed frame has that many rows.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/parse_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset::trajectory;
  if (size < 1) return 0;
  const std::size_t n = data[0] % 16 + 1;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::int64_t step = 0;
  (void)parse_step_line(text, step);
  Frame frame;
  try {
    parse_frame(text, n, FrameSource{"fuzz.dat", 1, 0}, frame);
  } catch (const ParseError&) {
    return 0;
  }
  if (frame.size() != n) std::abort();
  return 0;
}
