#include "synopset/trajectory/frame_parser.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#if __has_include(<fast_float/fast_float.h>)
#include <fast_float/fast_float.h>
#define SYNOPSET_HAVE_FAST_FLOAT 1
#endif

#include "decimal.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/text_lines.hpp"

namespace synopset::trajectory {
namespace {

// Character classes by table (one load instead of two comparisons on the hot path).
constexpr std::uint8_t kBlank = 1, kEol = 2;
constexpr auto kCharClass = [] {
  std::array<std::uint8_t, 256> t{};
  t[' '] = t['\t'] = kBlank;
  t['\n'] = t['\r'] = kEol;
  return t;
}();
inline bool is_blank(char c) {
  return kCharClass[static_cast<unsigned char>(c)] == kBlank;
}
inline bool is_eol(char c) {
  return kCharClass[static_cast<unsigned char>(c)] == kEol;
}
inline bool is_delimiter(char c) {
  return kCharClass[static_cast<unsigned char>(c)] != 0;
}

// One number at p (an optional leading '+' is accepted, as oxDNA tools sometimes write it).
inline const char* parse_double(const char* p, const char* end, double& v) {
  if (p < end && *p == '+') ++p;
#ifdef SYNOPSET_HAVE_FAST_FLOAT
  auto r = fast_float::from_chars(p, end, v);
#else
  auto r = std::from_chars(p, end, v);
#endif
  return r.ec == std::errc() ? r.ptr : nullptr;
}

// Parses up to `max` numbers from a line into `out`; returns how many, max + 1 when there are more, or
// -1 on a bad token.
int parse_numbers(std::string_view s, double* out, int max) {
  const char* p = s.data();
  const char* end = p + s.size();
  int n = 0;
  while (true) {
    while (p < end && is_blank(*p)) ++p;
    if (p == end) return n;
    if (n == max) return max + 1;
    const char* q = parse_double(p, end, out[n]);
    if (q == nullptr || (q < end && !is_blank(*q))) return -1;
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

// The nucleotide rows of a frame, parsed in one pass over the text without splitting it into lines
// first (this loop is the hot path of every frame read).
class RowParser {
 public:
  RowParser(const char* p, const char* end, std::size_t line, const FrameSource& src)
      : p_(p), end_(end), line_(line), src_(src) {}

  void parse_into(std::size_t expected_n, Frame& out) {
    double v[9];
    std::size_t row = 0;
    while (next_line_start()) {
      const std::size_t at = line_;
      const int k = row_tokens(row, v);
      if (row == expected_n)
        fail(at, "more nucleotide rows than the topology's " + std::to_string(expected_n) +
                     " (do topology and trajectory belong together?)");
      check_columns(k, at, out);
      for (int i = 0; i < 9; ++i)
        if (!std::isfinite(v[i]))
          fail(at,
               "non-finite number in row " + std::to_string(row + 1) + ", column " + std::to_string(i + 1));
      out.r[row] = {v[0], v[1], v[2]};
      out.a1[row] = {v[3], v[4], v[5]};
      out.a3[row] = {v[6], v[7], v[8]};
      ++row;
    }
    if (row != expected_n)
      throw ParseError(src_.file, line_,
                       "expected " + std::to_string(expected_n) +
                           " nucleotide rows (the topology's N), got " + std::to_string(row) +
                           " (truncated frame, or a topology that does not belong to it?)",
                       src_.index, ParseError::Kind::kTruncated);
  }

  std::size_t line() const { return line_; }

 private:
  // The tokens of the row at p_, up to its line end: converts the first 9 into v (the Frame keeps only
  // r, a1, a3) and only checks that the others (velocities) are numbers. Returns the column count.
  int row_tokens(std::size_t row, double* v) {
    int k = 0;
    while (k < 9) {
      accept(convert(v[k]), row);
      if (++k, at_line_end()) return k;
    }
    while (true) {
      if (k == 15) fail(line_, "expected 9 or 15 columns, got more than 15");
      accept(skip(), row);
      if (++k, at_line_end()) return k;
    }
  }

  // Moves past a token that ends at q (nullptr: not a number) and the blanks after it.
  void accept(const char* q, std::size_t row) {
    if (q == nullptr) fail_not_a_number(row);
    while (q < end_ && is_blank(*q)) ++q;  // a local: the member would be stored every step
    p_ = q;
  }
  [[noreturn, gnu::noinline]] void fail_not_a_number(std::size_t row) const {
    fail(line_, "not a number in row " + std::to_string(row + 1) + ": '" + token() + "'");
  }
  bool at_line_end() const { return p_ == end_ || is_eol(*p_); }

  // The fast paths take only a whole token of the common shape; anything else goes to the general
  // parser, so accepted text, values and errors are the same as with it alone. Both return the end of a
  // whole token, or nullptr.
  bool token_ends_at(const char* q) const { return q != nullptr && (q == end_ || is_delimiter(*q)); }

  const char* convert(double& v) const {
    const char* q = detail::parse_plain_decimal(p_, end_, v);
    if (token_ends_at(q)) return q;
    q = parse_double(p_, end_, v);
    return token_ends_at(q) ? q : nullptr;
  }

  const char* skip() const {
    const char* q = detail::skip_plain_decimal(p_, end_);
    if (token_ends_at(q)) return q;
    double unused;
    q = parse_double(p_, end_, unused);
    return token_ends_at(q) ? q : nullptr;
  }

  // Skips line ends and blank lines; leaves p_ on the first character of the next non-blank line.
  bool next_line_start() {
    while (p_ < end_) {
      const char c = *p_;
      if (c == '\n') {
        ++p_;
        ++line_;
      } else if (c == '\r') {
        ++p_;
        if (p_ < end_ && *p_ == '\n') ++p_;
        ++line_;
      } else if (is_blank(c)) {
        ++p_;
      } else {
        return true;
      }
    }
    return false;
  }

  void check_columns(int k, std::size_t at, Frame& out) {
    if (k != 9 && k != 15) fail(at, "expected 9 or 15 columns, got " + std::to_string(k));
    if (out.columns == 0) out.columns = k;
    if (k != out.columns)
      fail(at, "expected " + std::to_string(out.columns) + " columns like the frame's first row, got " +
                   std::to_string(k));
  }

  std::string token() const {
    const char* e = p_;
    while (e < end_ && !is_blank(*e) && !is_eol(*e) && e - p_ < 32) ++e;
    std::string t(p_, e);
    for (char& c : t)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return t;
  }

  [[noreturn]] void fail(std::size_t at, const std::string& msg) const {
    throw ParseError(src_.file, at, msg, src_.index);
  }

  const char* p_;
  const char* end_;
  std::size_t line_;  // line number of the line p_ is on
  const FrameSource& src_;
};

}  // namespace

bool parse_step_line(std::string_view text, std::int64_t& step) {
  std::size_t end = text.find_first_of("\r\n");
  std::string_view rest;
  if (!header_value(LineReader::trim(text.substr(0, end)), 't', rest)) return false;
  rest = LineReader::trim(rest);
  if (rest.empty()) return false;
  std::int64_t i = 0;
  auto [ip, iec] = std::from_chars(rest.data(), rest.data() + rest.size(), i);
  if (iec == std::errc() && ip == rest.data() + rest.size()) {
    step = i;
    return true;
  }
  double v = 0;  // some tools write the step as a float ("t = 1e+06")
  const char* p = parse_double(rest.data(), rest.data() + rest.size(), v);
  if (p != rest.data() + rest.size() || !std::isfinite(v) || std::fabs(v) > 9.2e18) return false;
  step = static_cast<std::int64_t>(std::llround(v));
  return true;
}

void parse_frame(std::string_view text, std::size_t expected_n, const FrameSource& src, Frame& out) {
  LineReader lines(text, src.first_line);
  LineReader::Line line;
  auto fail = [&](std::size_t at, const std::string& msg) -> void {
    throw ParseError(src.file, at, msg, src.index);
  };
  if (!lines.next_nonblank(line) || !parse_step_line(line.text, out.step))
    fail(line.number ? line.number : src.first_line,
         "expected 't = STEP', got '" + std::string(line.text.substr(0, 40)) + "'");
  std::string_view rest;
  double v[16];
  if (!lines.next_nonblank(line))
    throw ParseError(src.file, lines.line_number(), "frame ends after its 't = ' line", src.index,
                     ParseError::Kind::kTruncated);
  if (!header_value(line.text, 'b', rest) || parse_numbers(rest, v, 3) != 3)
    fail(line.number, "expected 'b = Lx Ly Lz', got '" + std::string(line.text.substr(0, 40)) + "'");
  out.box = {v[0], v[1], v[2]};
  if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && v[0] > 0 && v[1] > 0 &&
        v[2] > 0))
    fail(line.number, "box lengths must be finite and positive");
  out.resize(expected_n);
  out.has_energy = false;
  out.energy = {};
  out.columns = 0;
  // The optional E line: peek at the next non-blank line.
  LineReader peek = lines;
  if (peek.next_nonblank(line) && header_value(line.text, 'E', rest)) {
    int k = parse_numbers(rest, v, 3);
    if (k < 1 || k > 3) fail(line.number, "expected 'E = Etot U K'");
    for (int i = 0; i < k; ++i) out.energy[i] = v[i];
    out.has_energy = true;
    lines = peek;
  }
  const std::size_t offset = lines.offset();
  RowParser rows(text.data() + offset, text.data() + text.size(), lines.line_number() + 1, src);
  rows.parse_into(expected_n, out);
}

}  // namespace synopset::trajectory
