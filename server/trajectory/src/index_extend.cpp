#include "index_extend.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <system_error>

#include "frame_scan.hpp"
#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "zstd_frames.hpp"

namespace synopset::trajectory {
namespace {

constexpr std::uint64_t kMaxGap = 1 << 20;            // non-frame bytes we look at before giving up
constexpr std::uint64_t kMaxFrameBytes = 4ull << 30;  // a last frame we are willing to read whole

std::string read_string(int fd, std::uint64_t begin, std::uint64_t n) {
  std::string s(n, '\0');
  if (!read_exact(fd, begin, s.data(), n))
    throw std::system_error(errno ? errno : EIO, std::generic_category(), "reading the trajectory");
  return s;
}

// Bytes between the indexed end and the first header must be blank: otherwise they are rows that do not
// belong to a frame (a frame with more rows than N) or not a trajectory at all.
void check_gap(int fd, const std::string& file, const FrameIndex& index, std::uint64_t gap_end) {
  const std::uint64_t begin = index.end();
  if (gap_end <= begin) return;
  const std::string s = read_string(fd, begin, std::min(gap_end - begin, kMaxGap));
  std::uint64_t line = index.end_line();
  for (char c : s) {
    if (c == '\n')
      ++line;
    else if (c != ' ' && c != '\t' && c != '\r') {
      if (index.frames() == 0)
        throw ParseError(file, line,
                         "expected 't = STEP' (the first line of a frame): not an oxDNA trajectory?");
      throw ParseError(file, line,
                       "text after the end of frame " + std::to_string(index.frames() - 1) +
                           " (more rows than the topology's N?)");
    }
  }
  if (gap_end - begin > kMaxGap) throw ParseError(file, line, "more than 1 MiB without a frame header");
}

std::int64_t step_of(int fd, const std::string& file, const FrameMark& m, std::int64_t frame) {
  if (m.step_ok) return m.step;
  std::int64_t step = 0;
  // The scan window cut the header line: read it whole.
  std::string s(4096, '\0');
  std::size_t n = 0;
  while (n < s.size()) {
    const ssize_t k = ::pread(fd, s.data() + n, s.size() - n, static_cast<off_t>(m.offset + n));
    if (k <= 0) break;
    n += static_cast<std::size_t>(k);
  }
  s.resize(n);
  if (!parse_step_line(s, step))
    throw ParseError(file, m.line, "expected 't = STEP' with an integer step", frame);
  return step;
}

// Rows of a whole frame's text: non-blank lines other than its t/b/E header lines.
std::size_t count_rows(const std::string& text) {
  std::size_t rows = 0, header = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t e = text.find('\n', i);
    if (e == std::string::npos) e = text.size();
    std::size_t j = i;
    while (j < e && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r')) ++j;
    if (j < e) {
      const char c = text[j];
      if (header < 3 && (c == 't' || c == 'b' || c == 'E'))
        ++header;
      else
        ++rows;
    }
    i = e + 1;
  }
  return rows;
}

// With two headers found, frame 0 is whole: a row count other than N means the topology is another one.
void check_first_frame(int fd, const std::string& file, const FrameMark& a, const FrameMark& b,
                       std::size_t nucleotides) {
  const std::size_t rows = count_rows(read_string(fd, a.offset, b.offset - a.offset));
  if (rows != nucleotides)
    throw ParseError(file, a.line,
                     "the trajectory's frames have " + std::to_string(rows) +
                         " nucleotide rows but the topology has " + std::to_string(nucleotides) +
                         " nucleotides: they do not belong together",
                     0);
}

}  // namespace

TailIndex index_tail(int fd, const std::string& file, const FrameIndex& index, std::uint64_t size,
                     std::size_t nucleotides, parallel::ThreadBudget& budget,
                     const std::function<void(double)>& progress) {
  const FileEncoding enc = detect_encoding(fd, size, file);
  if (enc.encoding == Encoding::kZstd)
    return index_zstd_tail(fd, file, index, enc.data_begin, size, nucleotides, budget, progress);
  TailIndex out;
  const std::uint64_t begin = index.end();
  if (size <= begin) return out;
  out.scanned = size - begin;
  const double total = static_cast<double>(size - begin);
  ScanResult scan = scan_frames(fd, begin, size, index.end_line(), budget, [&](std::uint64_t done) {
    if (progress) progress(std::min(1.0, static_cast<double>(done) / total));
  });
  const auto& marks = scan.marks;
  check_gap(fd, file, index, marks.empty() ? size : marks.front().offset);
  if (marks.empty()) {
    if (begin == 0) throw ParseError(file, 1, "no frame header ('t = STEP') found: not an oxDNA trajectory?");
    return out;
  }
  auto frame_no = [&](std::size_t k) { return static_cast<std::int64_t>(index.frames() + k); };
  if (index.frames() == 0 && marks.size() >= 2) check_first_frame(fd, file, marks[0], marks[1], nucleotides);
  for (std::size_t k = 0; k + 1 < marks.size(); ++k) {
    const std::uint64_t lines = marks[k + 1].line - marks[k].line;
    if (lines < nucleotides + 2)
      throw ParseError(file, marks[k].line,
                       "frame has " + std::to_string(lines) + " lines, too few for the topology's " +
                           std::to_string(nucleotides) +
                           " nucleotide rows (do topology and trajectory belong "
                           "together?)",
                       frame_no(k), ParseError::Kind::kTruncated);
    out.added.offsets.push_back(marks[k].offset);
    out.added.lines.push_back(marks[k].line);
    out.added.steps.push_back(step_of(fd, file, marks[k], frame_no(k)));
  }
  // The last frame: complete only when it parses with N rows and ends with a line end.
  const FrameMark& last = marks.back();
  if (size - last.offset > kMaxFrameBytes)
    throw ParseError(file, last.line, "frame larger than 4 GiB", frame_no(marks.size() - 1));
  const std::string text = read_string(fd, last.offset, size - last.offset);
  const std::size_t rows_seen = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  bool complete = false;
  std::string why;
  try {
    Frame f;
    parse_frame(text, nucleotides, FrameSource{file, last.line, frame_no(marks.size() - 1)}, f);
    complete = text.back() == '\n';
    if (!complete) why = "its last line has no line end yet";
  } catch (const ParseError& e) {
    // With a final line end every line is whole: only missing rows mean "still being written".
    if (text.back() == '\n' && e.kind() != ParseError::Kind::kTruncated) throw;
    why = e.message();
  }
  if (complete) {
    out.added.offsets.push_back(last.offset);
    out.added.lines.push_back(last.line);
    out.added.steps.push_back(step_of(fd, file, last, frame_no(marks.size() - 1)));
    out.added.offsets.push_back(size);
    out.added.lines.push_back(scan.end_line);
  } else {
    out.added.offsets.push_back(last.offset);
    out.added.lines.push_back(last.line);
    out.warning = "incomplete last frame " + std::to_string(frame_no(marks.size() - 1)) + " at line " +
                  std::to_string(last.line) + " (" + std::to_string(rows_seen) + " lines so far; " + why +
                  "): not served until complete";
  }
  return out;
}

}  // namespace synopset::trajectory
