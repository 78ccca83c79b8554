#include "frame_scan.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <memory>
#include <system_error>
#include <thread>

#include "synopset/trajectory/frame_parser.hpp"

namespace synopset::trajectory {
namespace {

constexpr std::size_t kChunk = std::size_t{4} << 20;  // bytes per pread
constexpr std::size_t kLook = 256;                    // bytes read past a chunk to see a header line whole

// One part of the range: [begin, end) of the file, line starts at newlines inside it.
struct Part {
  std::uint64_t begin = 0, end = 0;
  std::vector<FrameMark> marks;  // line = newlines in the part before the header (made absolute later)
  std::uint64_t newlines = 0;
};

inline bool header_at(const char* p, const char* end, FrameMark& m) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  if (p == end || *p != 't') return false;
  const char* q = p + 1;
  while (q < end && (*q == ' ' || *q == '\t')) ++q;
  if (q == end || *q != '=') return false;
  const char* e = static_cast<const char*>(std::memchr(q, '\n', static_cast<std::size_t>(end - q)));
  // A header line cut by the window end is re-read by the caller (step_ok false).
  m.step_ok = e != nullptr && parse_step_line(std::string_view(p, static_cast<std::size_t>(e - p)), m.step);
  return true;
}

void scan_part(int fd, std::uint64_t file_end, bool first_is_line_start, Part& part,
               std::atomic<std::uint64_t>& done, const std::function<void(std::uint64_t)>* progress) {
  std::unique_ptr<char[]> buf(new char[kChunk + kLook + 1]);
  for (std::uint64_t cs = part.begin; cs < part.end; cs += kChunk) {
    const std::uint64_t ce = std::min<std::uint64_t>(cs + kChunk, part.end);
    const std::uint64_t re = std::min<std::uint64_t>(ce + 1 + kLook, file_end);
    const auto n = static_cast<std::size_t>(re - cs);
    if (!read_exact(fd, cs, buf.get(), n))
      throw std::system_error(errno ? errno : EIO, std::generic_category(), "reading the trajectory");
    const char* base = buf.get();
    const char* stop = base + (ce - cs);  // newlines at positions < stop belong to this chunk
    const char* limit = base + n;
    FrameMark m;
    if (cs == part.begin && first_is_line_start && header_at(base, limit, m)) {
      m.offset = cs;
      m.line = part.newlines;
      part.marks.push_back(m);
    }
    const char* p = base;
    while (p < stop) {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(stop - p)));
      if (nl == nullptr) break;
      ++part.newlines;
      p = nl + 1;
      if (p < limit && header_at(p, limit, m)) {
        m.offset = cs + static_cast<std::uint64_t>(p - base);
        m.line = part.newlines;
        part.marks.push_back(m);
      }
    }
    const std::uint64_t total = done.fetch_add(ce - cs) + (ce - cs);
    if (progress != nullptr && *progress) (*progress)(total);
  }
}

}  // namespace

bool read_exact(int fd, std::uint64_t offset, char* buf, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t k = ::pread(fd, buf + got, n - got, static_cast<off_t>(offset + got));
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      if (k == 0) errno = 0;
      return false;
    }
    got += static_cast<std::size_t>(k);
  }
  return true;
}

ScanResult scan_frames(int fd, std::uint64_t begin, std::uint64_t end, std::uint64_t begin_line, int threads,
                       const std::function<void(std::uint64_t)>& progress) {
  const std::uint64_t len = end > begin ? end - begin : 0;
  // Parts of at least 16 MiB: below that a second thread costs more than it saves.
  const auto t = static_cast<std::uint64_t>(std::clamp<std::uint64_t>(len >> 24, 1, std::max(1, threads)));
  std::vector<Part> parts(t);
  for (std::uint64_t i = 0; i < t; ++i) {
    parts[i].begin = begin + len * i / t;
    parts[i].end = begin + len * (i + 1) / t;
  }
  std::atomic<std::uint64_t> done{0};
  std::vector<std::exception_ptr> errors(t);
  std::vector<std::thread> workers;
  for (std::uint64_t i = 1; i < t; ++i)
    workers.emplace_back([&, i] {
      try {
        scan_part(fd, end, false, parts[i], done, nullptr);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  try {
    scan_part(fd, end, true, parts[0], done, &progress);
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (auto& w : workers) w.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  ScanResult out;
  std::uint64_t line = begin_line;
  for (auto& part : parts) {
    for (auto& m : part.marks) {
      m.line += line;
      out.marks.push_back(m);
    }
    line += part.newlines;
  }
  out.end_line = line;
  return out;
}

}  // namespace synopset::trajectory
