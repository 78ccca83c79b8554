#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace synopset::trajectory {

/// An input file is malformed. what() reads "file:line: message" (with "frame N: " before the message
/// when the error is inside a trajectory frame). line is 1-based, 0 when no line applies; frame is
/// 0-based, -1 when not in a frame.
class ParseError : public std::runtime_error {
 public:
  /// kTruncated: the input ended early (fewer rows than expected); kMalformed: anything else.
  enum class Kind { kMalformed, kTruncated };
  ParseError(std::string file, std::size_t line, std::string message, std::int64_t frame = -1,
             Kind kind = Kind::kMalformed);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::int64_t frame() const { return frame_; }
  const std::string& message() const { return message_; }
  Kind kind() const { return kind_; }

 private:
  std::string file_;
  std::size_t line_;
  std::int64_t frame_;
  std::string message_;
  Kind kind_;
};

}  // namespace synopset::trajectory
