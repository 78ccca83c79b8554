#include "synopset/trajectory/trajectory_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <mutex>

#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::trajectory {

// offsets[i] is the byte offset of frame i's `t = ` line; offsets[frames] the end of the last complete frame.
struct TrajectoryStore::Index {
  std::vector<std::uint64_t> offsets;
  std::vector<std::int64_t> steps;
  std::vector<std::uint64_t> lines;  // 1-based line number of each frame's `t = ` line
  std::string tail_warning;
};

namespace {

std::uint64_t file_size(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0) return 0;
  return static_cast<std::uint64_t>(st.st_size);
}

bool read_exact(int fd, std::uint64_t offset, char* buf, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    ssize_t k = pread(fd, buf + done, n - done, static_cast<off_t>(offset + done));
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

}  // namespace

TrajectoryStore::TrajectoryStore(std::filesystem::path path, std::size_t nucleotides, StoreOptions options)
    : path_(std::move(path)), nucleotides_(nucleotides), options_(std::move(options)), index_(std::make_unique<Index>()) {}

TrajectoryStore::~TrajectoryStore() {
  if (fd_ >= 0) close(fd_);
}

std::unique_ptr<TrajectoryStore> TrajectoryStore::open(const std::filesystem::path& path, std::size_t nucleotides,
                                                       StoreOptions options) {
  std::unique_ptr<TrajectoryStore> s(new TrajectoryStore(path, nucleotides, std::move(options)));
  s->fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (s->fd_ < 0) throw ParseError(path.string(), 0, std::string("cannot open trajectory: ") + std::strerror(errno));
  s->refresh();
  if (s->frame_count() == 0) {
    std::string why = s->index_->tail_warning.empty() ? "no frame ('t = STEP' line) found" : s->index_->tail_warning;
    throw ParseError(path.string(), 1, "no complete frame: " + why);
  }
  Frame f;
  s->read_frame(0, f);
  s->columns_ = f.columns;
  return s;
}

std::size_t TrajectoryStore::frame_count() const {
  std::shared_lock lock(mutex_);
  return index_->steps.size();
}

std::int64_t TrajectoryStore::step(std::size_t frame) const {
  std::shared_lock lock(mutex_);
  return index_->steps.at(frame);
}

std::string TrajectoryStore::tail_warning() const {
  std::shared_lock lock(mutex_);
  return index_->tail_warning;
}

void TrajectoryStore::read_frame(std::size_t frame, Frame& out) const {
  std::uint64_t begin, end, line;
  {
    std::shared_lock lock(mutex_);
    if (frame >= index_->steps.size())
      throw ParseError(path_.string(), 0, "frame " + std::to_string(frame) + " out of range");
    begin = index_->offsets[frame];
    end = index_->offsets[frame + 1];
    line = index_->lines[frame];
  }
  thread_local std::string buf;
  buf.resize(end - begin);
  if (!read_exact(fd_, begin, buf.data(), buf.size()))
    throw ParseError(path_.string(), line, "file shrank under us while reading", static_cast<std::int64_t>(frame));
  parse_frame(buf, nucleotides_, FrameSource{path_.string(), line, static_cast<std::int64_t>(frame)}, out);
}

// Simple single-threaded scan for `t = ` at line starts from the end of the indexed part.
RefreshResult TrajectoryStore::refresh() {
  RefreshResult result;
  const std::uint64_t size = file_size(fd_);
  Index next;
  {
    std::shared_lock lock(mutex_);
    next = *index_;
  }
  if (!next.offsets.empty() && size < next.offsets.back()) {
    next = Index{};
    result.reindexed = true;
  }
  std::uint64_t pos = next.offsets.empty() ? 0 : next.offsets.back();
  std::uint64_t line = next.lines.empty() ? 1 : next.lines.back();
  if (!next.offsets.empty()) {
    next.offsets.pop_back();
    next.lines.pop_back();
  }
  std::string buf(size - pos, '\0');
  if (!read_exact(fd_, pos, buf.data(), buf.size())) buf.clear();
  std::vector<std::uint64_t> starts, start_lines;
  bool at_line_start = pos == 0 || true;
  for (std::size_t i = 0; i < buf.size(); ++i) {
    if (at_line_start && buf.compare(i, 1, "t") == 0) {
      std::size_t j = i + 1;
      while (j < buf.size() && (buf[j] == ' ' || buf[j] == '\t')) ++j;
      if (j < buf.size() && buf[j] == '=') {
        starts.push_back(pos + i);
        start_lines.push_back(line);
      }
    }
    at_line_start = buf[i] == '\n' || (buf[i] == '\r' && (i + 1 >= buf.size() || buf[i + 1] != '\n'));
    if (at_line_start) ++line;
  }
  Frame scratch;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::uint64_t b = starts[k], e = k + 1 < starts.size() ? starts[k + 1] : size;
    std::string_view text(buf.data() + (b - pos), e - b);
    const bool last = k + 1 == starts.size();
    if (last && (text.empty() || text.back() != '\n')) {
      next.tail_warning = "incomplete last frame at line " + std::to_string(start_lines[k]) + " (not served until complete)";
      next.offsets.push_back(b);
      next.lines.push_back(start_lines[k]);
      break;
    }
    try {
      parse_frame(text, nucleotides_, FrameSource{path_.string(), start_lines[k], static_cast<std::int64_t>(next.steps.size())}, scratch);
    } catch (const ParseError& e) {
      if (!last) throw;
      next.tail_warning = std::string("incomplete last frame: ") + e.what();
      next.offsets.push_back(b);
      next.lines.push_back(start_lines[k]);
      break;
    }
    next.offsets.push_back(b);
    next.lines.push_back(start_lines[k]);
    next.steps.push_back(scratch.step);
    ++result.new_frames;
    if (last) {
      next.offsets.push_back(e);
      next.lines.push_back(line);
      next.tail_warning.clear();
    }
  }
  if (starts.empty() && !next.offsets.empty() == false) {
    next.offsets.push_back(pos);
    next.lines.push_back(line);
  }
  if (next.offsets.size() == next.steps.size()) {
    next.offsets.push_back(pos);
    next.lines.push_back(line);
  }
  std::unique_lock lock(mutex_);
  *index_ = std::move(next);
  return result;
}

}  // namespace synopset::trajectory
