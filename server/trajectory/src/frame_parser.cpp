#include "synopset/trajectory/frame_parser.hpp"

#include <charconv>
#include <cmath>

#include "synopset/trajectory/parse_error.hpp"
#include "text_lines.hpp"

namespace synopset::trajectory {
namespace {

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Parses up to `max` numbers from a line into `out`; returns how many, or -1 on a bad token.
int parse_numbers(std::string_view s, double* out, int max) {
  const char* p = s.data();
  const char* end = p + s.size();
  int n = 0;
  while (true) {
    while (p < end && is_blank(*p)) ++p;
    if (p == end) return n;
    if (n == max) return max + 1;
    if (*p == '+') ++p;
    auto [q, ec] = std::from_chars(p, end, out[n]);
    if (ec != std::errc() || (q < end && !is_blank(*q))) return -1;
    ++n;
    p = q;
  }
}

// `key = values...`: checks the key and returns the text after '='.
bool header_value(std::string_view line, char key, std::string_view& rest) {
  if (line.size() < 2 || line[0] != key) return false;
  std::size_t i = 1;
  while (i < line.size() && is_blank(line[i])) ++i;
  if (i >= line.size() || line[i] != '=') return false;
  rest = line.substr(i + 1);
  return true;
}

}  // namespace

bool parse_step_line(std::string_view text, std::int64_t& step) {
  std::size_t end = text.find_first_of("\r\n");
  std::string_view rest;
  if (!header_value(LineReader::trim(text.substr(0, end)), 't', rest)) return false;
  rest = LineReader::trim(rest);
  double v = 0;
  auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
  if (ec != std::errc() || p != rest.data() + rest.size() || !std::isfinite(v)) return false;
  step = static_cast<std::int64_t>(std::llround(v));
  return true;
}

void parse_frame(std::string_view text, std::size_t expected_n, const FrameSource& src, Frame& out) {
  LineReader lines(text, src.first_line);
  LineReader::Line line;
  auto fail = [&](std::size_t at, const std::string& msg) -> void { throw ParseError(src.file, at, msg, src.index); };
  if (!lines.next_nonblank(line) || !parse_step_line(line.text, out.step))
    fail(line.number ? line.number : src.first_line, "expected 't = STEP'");
  std::string_view rest;
  double v[16];
  if (!lines.next_nonblank(line) || !header_value(line.text, 'b', rest) || parse_numbers(rest, v, 3) != 3)
    fail(line.number, "expected 'b = Lx Ly Lz'");
  out.box = {v[0], v[1], v[2]};
  if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && v[0] > 0 && v[1] > 0 && v[2] > 0))
    fail(line.number, "box lengths must be finite and positive");
  out.resize(expected_n);
  out.has_energy = false;
  out.energy = {};
  out.columns = 0;
  std::size_t row = 0;
  bool first = true;
  while (lines.next_nonblank(line)) {
    if (first && header_value(line.text, 'E', rest)) {
      first = false;
      int k = parse_numbers(rest, v, 3);
      if (k < 1) fail(line.number, "expected 'E = Etot U K'");
      for (int i = 0; i < k && i < 3; ++i) out.energy[i] = v[i];
      out.has_energy = true;
      continue;
    }
    first = false;
    if (row == expected_n)
      fail(line.number, "more than the topology's " + std::to_string(expected_n) + " nucleotide rows");
    int k = parse_numbers(line.text, v, 15);
    if (k < 0) fail(line.number, "not a number in row " + std::to_string(row + 1));
    if (k != 9 && k != 15)
      fail(line.number, "expected 9 or 15 columns, got " + std::to_string(k > 15 ? 16 : k) + (k > 15 ? "+" : ""));
    if (out.columns == 0) out.columns = k;
    if (k != out.columns)
      fail(line.number, "expected " + std::to_string(out.columns) + " columns like the frame's first row, got " +
                            std::to_string(k));
    for (int i = 0; i < 9; ++i)
      if (!std::isfinite(v[i])) fail(line.number, "non-finite number in row " + std::to_string(row + 1));
    out.r[row] = {v[0], v[1], v[2]};
    out.a1[row] = {v[3], v[4], v[5]};
    out.a3[row] = {v[6], v[7], v[8]};
    ++row;
  }
  if (row != expected_n)
    fail(lines.line_number(), "expected " + std::to_string(expected_n) + " nucleotide rows (the topology's N), got " +
                                  std::to_string(row));
}

}  // namespace synopset::trajectory
