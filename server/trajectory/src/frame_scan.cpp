#include "frame_scan.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>

#include "synopset/trajectory/frame_parser.hpp"

namespace synopset::trajectory {
namespace {

constexpr std::size_t kChunk = std::size_t{4} << 20;  // bytes per pread
constexpr std::size_t kReadAhead = 4 * kChunk;        // bytes asked for ahead of the chunk being read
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

// Sums the bytes scanned by all parts and reports the total from one thread at a time, never less than
// before (a busy reporter is skipped: the next one reports a larger total).
struct Progress {
  std::atomic<std::uint64_t> done{0};
  std::mutex mutex;
  const std::function<void(std::uint64_t)>& report;
  void add(std::uint64_t bytes) {
    done += bytes;
    std::unique_lock lock(mutex, std::try_to_lock);
    if (lock.owns_lock() && report) report(done.load());
  }
};

void scan_part(int fd, std::uint64_t file_end, bool first_is_line_start, Part& part, Progress& progress) {
  std::unique_ptr<char[]> buf(new char[kChunk + kLook + 1]);
  for (std::uint64_t cs = part.begin; cs < part.end; cs += kChunk) {
    const std::uint64_t ce = std::min<std::uint64_t>(cs + kChunk, part.end);
    const std::uint64_t re = std::min<std::uint64_t>(ce + 1 + kLook, file_end);
    const auto n = static_cast<std::size_t>(re - cs);
    // Ask for the part's next chunks while this one is read and scanned: a cold file then streams from
    // the disk even when one thread scans it (the index reader), instead of waiting on each read in turn.
    if (ce < part.end)
      ::posix_fadvise(fd, static_cast<off_t>(ce),
                      static_cast<off_t>(std::min<std::uint64_t>(kReadAhead, part.end - ce)),
                      POSIX_FADV_WILLNEED);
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
    progress.add(ce - cs);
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

ScanResult scan_frames(int fd, std::uint64_t begin, std::uint64_t end, std::uint64_t begin_line,
                       parallel::ThreadBudget& budget, const std::function<void(std::uint64_t)>& progress) {
  const std::uint64_t len = end > begin ? end - begin : 0;
  const std::uint64_t t = std::max<std::uint64_t>(1, len / kScanPartBytes);
  std::vector<Part> parts(t);
  for (std::uint64_t i = 0; i < t; ++i) {
    parts[i].begin = begin + len * i / t;
    parts[i].end = begin + len * (i + 1) / t;
  }
  Progress done{{}, {}, progress};
  parallel::parallel_for(budget, t, 1,
                         [&](std::size_t i, std::size_t) { scan_part(fd, end, i == 0, parts[i], done); });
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
