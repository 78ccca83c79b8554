#include "synopset/trajectory/parse_error.hpp"

namespace synopset::trajectory {
namespace {
std::string format(const std::string& file, std::size_t line, const std::string& message,
                   std::int64_t frame) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (frame >= 0) out += "frame " + std::to_string(frame) + ": ";
  return out + message;
}
}  // namespace

ParseError::ParseError(std::string file, std::size_t line, std::string message, std::int64_t frame, Kind kind)
    : std::runtime_error(format(file, line, message, frame)),
      file_(std::move(file)),
      line_(line),
      frame_(frame),
      message_(std::move(message)),
      kind_(kind) {}

}  // namespace synopset::trajectory
