#pragma once
// The one line splitting of every text reader (topology, trajectory frames, design files; SPEC §2):
// LF, CRLF and lone CR end lines; blanks are spaces and tabs; a line of blanks only is blank.
#include <cstddef>
#include <string_view>
#include <vector>

namespace synopset::trajectory {

/// Iterates the lines of a text buffer; accepts LF, CRLF and lone CR; strips trailing CR/blanks/tabs.
class LineReader {
 public:
  struct Line {
    std::string_view text;   ///< without the line end, trimmed of leading and trailing blanks and tabs
    std::size_t number = 0;  ///< 1-based
  };
  explicit LineReader(std::string_view text, std::size_t first_line = 1)
      : text_(text), line_(first_line - 1) {}

  /// Next line; false at the end of the buffer.
  bool next(Line& out) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = pos_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
    out.text = trim(text_.substr(pos_, end - pos_));
    out.number = ++line_;
    if (end < text_.size() && text_[end] == '\r') ++end;
    if (end < text_.size() && text_[end] == '\n') ++end;
    pos_ = end;
    return true;
  }
  /// Next line that is not blank.
  bool next_nonblank(Line& out) {
    while (next(out))
      if (!out.text.empty()) return true;
    return false;
  }
  std::size_t line_number() const { return line_; }
  std::size_t offset() const { return pos_; }

  static std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

/// All lines of `text` by LineReader's rules, for readers that look at a file more than once.
inline std::vector<LineReader::Line> split_lines(std::string_view text) {
  std::vector<LineReader::Line> out;
  LineReader reader(text);
  LineReader::Line line;
  while (reader.next(line)) out.push_back(line);
  return out;
}

/// Splits on blanks and tabs.
inline std::vector<std::string_view> split_fields(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace synopset::trajectory
