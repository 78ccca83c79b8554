#include "occupancy_store.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstring>

namespace synopset::analysis::detail {
namespace {

bool pread_all(int fd, void* data, std::size_t n, std::uint64_t at) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t got = ::pread(fd, p, n, static_cast<off_t>(at));
    if (got <= 0) return false;
    p += got;
    at += static_cast<std::uint64_t>(got);
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

}  // namespace

OccupancyStore::OccupancyStore(std::size_t nucleotides, std::size_t chunk_frames)
    : nucleotides_(nucleotides), chunk_frames_(std::clamp<std::size_t>(chunk_frames, 1, 65535)) {}

OccupancyStore::~OccupancyStore() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t OccupancyStore::chunks_in_memory() const {
  std::lock_guard lock(mutex_);
  return memory_.size();
}

void OccupancyStore::add(std::size_t frame, const std::vector<Status>& status) {
  std::lock_guard lock(mutex_);
  ChunkCounts& c = memory_[frame / chunk_frames_];
  if (c.correct.empty()) {
    c.correct.assign(nucleotides_, 0);
    c.incorrect.assign(nucleotides_, 0);
  }
  for (std::size_t i = 0; i < nucleotides_; ++i) {
    c.correct[i] += status[i] == Status::correct;
    c.incorrect[i] += status[i] == Status::incorrect || status[i] == Status::single_bonded;
  }
  if (++c.frames == chunk_frames_) advance_leading();
}

void OccupancyStore::advance_leading() {
  for (;;) {
    const auto it = memory_.find(leading_);
    if (leading_ >= file_chunks_ && (it == memory_.end() || it->second.frames != chunk_frames_)) return;
    ++leading_;
  }
}

std::size_t OccupancyStore::exact_prefix(std::size_t total) const {
  std::lock_guard lock(mutex_);
  const std::size_t start = leading_ * chunk_frames_;
  if (start >= total) return total;
  const auto it = memory_.find(leading_);
  return it != memory_.end() && it->second.frames == total - start ? total : start;
}

bool OccupancyStore::has_chunk(std::size_t c, std::size_t frames) const {
  std::lock_guard lock(mutex_);
  if (c < file_chunks_) return frames == chunk_frames_;
  const auto it = memory_.find(c);
  return it != memory_.end() && it->second.frames == frames;
}

bool OccupancyStore::read_chunk(std::size_t c, std::size_t frames, ChunkCounts& out) const {
  std::lock_guard lock(mutex_);
  if (c < file_chunks_) return frames == chunk_frames_ && read_from_file(c, out);
  const auto it = memory_.find(c);
  if (it == memory_.end() || it->second.frames != frames) return false;
  out = it->second;
  return true;
}

// With mutex_ held.
bool OccupancyStore::read_from_file(std::size_t c, ChunkCounts& out) const {
  out.frames = static_cast<std::uint32_t>(chunk_frames_);
  out.correct.resize(nucleotides_);
  out.incorrect.resize(nucleotides_);
  const std::uint64_t at = offset_ + c * chunk_bytes();
  return pread_all(fd_, out.correct.data(), 2 * nucleotides_, at) &&
         pread_all(fd_, out.incorrect.data(), 2 * nucleotides_, at + 2 * nucleotides_);
}

bool OccupancyStore::write_chunks(std::ostream& out, std::size_t frames, trajectory::Hasher& hash) const {
  std::vector<char> buf(chunk_bytes());
  ChunkCounts c;
  for (std::size_t k = 0; k * chunk_frames_ < frames; ++k) {
    if (!read_chunk(k, std::min(chunk_frames_, frames - k * chunk_frames_), c)) return false;
    std::memcpy(buf.data(), c.correct.data(), 2 * nucleotides_);
    std::memcpy(buf.data() + 2 * nucleotides_, c.incorrect.data(), 2 * nucleotides_);
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    hash.bytes(buf.data(), buf.size());
  }
  return static_cast<bool>(out);
}

bool OccupancyStore::check_file(int fd, std::uint64_t offset, std::size_t frames, std::uint64_t hash,
                                std::string& why) const {
  std::vector<std::uint16_t> buf(2 * nucleotides_);
  trajectory::Hasher h;
  for (std::size_t k = 0; k * chunk_frames_ < frames; ++k) {
    const std::size_t in_chunk = std::min(chunk_frames_, frames - k * chunk_frames_);
    if (!pread_all(fd, buf.data(), chunk_bytes(), offset + k * chunk_bytes())) {
      why = "cache damaged: the file has the wrong length";
      return false;
    }
    h.bytes(buf.data(), chunk_bytes());
    for (std::size_t i = 0; i < nucleotides_; ++i)
      if (std::size_t{buf[i]} + buf[nucleotides_ + i] > in_chunk) {
        why = "cache damaged: nucleotide " + std::to_string(i) + " counted in more frames than chunk " +
              std::to_string(k) + " has";
        return false;
      }
  }
  if (h.value() != hash) {
    why = "cache damaged: per-nucleotide checksum mismatch";
    return false;
  }
  return true;
}

bool OccupancyStore::use_file(int fd, std::uint64_t offset, std::size_t frames) {
  std::lock_guard lock(mutex_);
  const std::size_t whole = frames / chunk_frames_;
  ChunkCounts tail;
  const bool load_tail = frames % chunk_frames_ != 0 && memory_.find(whole) == memory_.end();
  if (load_tail) {
    const int old_fd = fd_;
    const std::uint64_t old_offset = offset_;
    fd_ = fd;
    offset_ = offset;
    const bool ok = read_from_file(whole, tail);
    fd_ = old_fd;
    offset_ = old_offset;
    if (!ok) {
      ::close(fd);
      return false;
    }
    tail.frames = static_cast<std::uint32_t>(frames % chunk_frames_);
    memory_[whole] = std::move(tail);
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
  offset_ = offset;
  file_chunks_ = whole;
  memory_.erase(memory_.begin(), memory_.lower_bound(file_chunks_));
  advance_leading();
  return true;
}

namespace {

struct Span {
  std::size_t a, b;
  bool subtract;
};

template <class C>
void add_into(std::vector<std::int64_t>& to, const C& from, int sign) {
  for (std::size_t i = 0; i < to.size(); ++i) to[i] += sign * static_cast<std::int64_t>(from[i]);
}

}  // namespace

std::optional<OccupancyCounts> range_occupancy(const OccupancyStore& store, std::size_t total,
                                               std::size_t from, std::size_t to, std::size_t max_read,
                                               const FrameCounter& read) {
  const std::size_t chunk = store.chunk_frames();
  std::vector<std::size_t> whole;
  std::vector<Span> spans;
  std::size_t to_read = 0;
  for (std::size_t c = from / chunk; c * chunk < to; ++c) {
    const std::size_t begin = c * chunk, end = std::min(begin + chunk, total);
    const std::size_t lo = std::max(from, begin), hi = std::min(to, end);
    if (store.has_chunk(c, end - begin) && 2 * (hi - lo) >= end - begin) {
      whole.push_back(c);
      if (begin < lo) spans.push_back({begin, lo, true});
      if (hi < end) spans.push_back({hi, end, true});
    } else {
      spans.push_back({lo, hi, false});
    }
  }
  for (const Span& s : spans) to_read += s.b - s.a;
  if (to_read > max_read) return std::nullopt;
  const std::size_t n = store.nucleotides();
  std::vector<std::int64_t> correct(n, 0), incorrect(n, 0);
  ChunkCounts counts;
  for (const std::size_t c : whole) {
    if (!store.read_chunk(c, std::min(chunk, total - c * chunk), counts))
      throw AnalysisError("the SynopBond cache file cannot be read (chunk " + std::to_string(c) + ")");
    add_into(correct, counts.correct, 1);
    add_into(incorrect, counts.incorrect, 1);
  }
  for (const Span& s : spans) {
    const OccupancyCounts part = read(s.a, s.b);
    add_into(correct, part.correct, s.subtract ? -1 : 1);
    add_into(incorrect, part.incorrect, s.subtract ? -1 : 1);
  }
  OccupancyCounts out;
  out.from = from;
  out.to = to;
  out.frames_read = to_read;
  out.correct.assign(correct.begin(), correct.end());
  out.incorrect.assign(incorrect.begin(), incorrect.end());
  return out;
}

}  // namespace synopset::analysis::detail
