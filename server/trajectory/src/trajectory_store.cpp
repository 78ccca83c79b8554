#include "synopset/trajectory/trajectory_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <system_error>

#include "frame_index.hpp"
#include "frame_scan.hpp"
#include "index_extend.hpp"
#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/hash.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "zstd_frames.hpp"

namespace synopset::trajectory {

struct TrajectoryStore::Index : FrameIndex {
  std::string tail_warning;
  bool complete = true;  ///< indexed up to the end of the file seen (no byte limit cut the pass short)
  std::uint64_t file_bytes = 0;
};

/// The open file; replaced as a whole when the path points to another file.
struct TrajectoryStore::File {
  int fd = -1;
  dev_t dev = 0;
  ino_t ino = 0;
  ~File() {
    if (fd >= 0) ::close(fd);
  }
};

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr std::size_t kValidateFrames = 64;  // frames parsed by one parallel_for chunk of validate()

std::uint64_t file_size(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return 0;
  return static_cast<std::uint64_t>(st.st_size);
}

}  // namespace

std::filesystem::path TrajectoryStore::user_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x)
    return std::filesystem::path(x) / "synopset";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h)
    return std::filesystem::path(h) / ".cache" / "synopset";
  return std::filesystem::temp_directory_path() / "synopset-cache";
}

std::filesystem::path TrajectoryStore::cache_path(const std::filesystem::path& trajectory,
                                                  const StoreOptions& options) {
  std::error_code ec;
  std::filesystem::path abs = std::filesystem::absolute(trajectory, ec);
  if (ec) abs = trajectory;
  const std::string name = abs.filename().string();
  const std::string key = abs.string();
  const std::string hashed = name + "-" + hex64(hash_bytes(key.data(), key.size())) + ".synopset-index";
  if (!options.cache_dir.empty()) return options.cache_dir / hashed;
  const std::filesystem::path dir = abs.parent_path();
  if (::access(dir.c_str(), W_OK) == 0) return dir / (name + ".synopset-index");
  return user_cache_dir() / hashed;
}

TrajectoryStore::TrajectoryStore(std::filesystem::path path, std::size_t nucleotides, StoreOptions options)
    : path_(std::move(path)),
      nucleotides_(nucleotides),
      options_(std::move(options)),
      index_(std::make_unique<Index>()) {}

TrajectoryStore::~TrajectoryStore() = default;

std::unique_ptr<TrajectoryStore> TrajectoryStore::open(const std::filesystem::path& path,
                                                       std::size_t nucleotides, StoreOptions options) {
  if (nucleotides == 0) throw ParseError(path.string(), 0, "the topology has no nucleotides");
  std::unique_ptr<TrajectoryStore> s(new TrajectoryStore(path, nucleotides, std::move(options)));
  RefreshResult r;
  s->build(s->options_.use_cache, r, {}, s->options_.initial_index_bytes);
  if (s->frame_count() == 0) {
    if (s->index_->tail_warning.empty()) throw ParseError(path.string(), 1, "empty trajectory file");
    throw ParseError(path.string(), 1, "no complete frame: " + s->index_->tail_warning, 0,
                     ParseError::Kind::kTruncated);
  }
  Frame f;
  s->read_frame(0, f);
  s->columns_ = f.columns;
  return s;
}

std::shared_ptr<TrajectoryStore::File> TrajectoryStore::file() const {
  std::shared_lock lock(mutex_);
  return file_;
}

// Brings the index up to date with the file: reopens a replaced file, starts over when indexed content
// changed or the file shrank, loads the cache on first use, then indexes the tail.
void TrajectoryStore::build(bool allow_cache, RefreshResult& result,
                            const std::function<void()>& before_reindex, std::uint64_t max_bytes,
                            parallel::ThreadBudget* scan) {
  const double t0 = now_s();
  IndexStats stats;
  const std::string name = path_.string();
  std::shared_ptr<File> f = file();
  struct stat st {};
  const bool path_ok = ::stat(path_.c_str(), &st) == 0;
  if (!f || (path_ok && (st.st_dev != f->dev || st.st_ino != f->ino))) {
    auto nf = std::make_shared<File>();
    nf->fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (nf->fd < 0) throw ParseError(name, 0, std::string("cannot open trajectory: ") + std::strerror(errno));
    struct stat fst {};
    ::fstat(nf->fd, &fst);
    nf->dev = fst.st_dev;
    nf->ino = fst.st_ino;
    if (f) {
      result.reindexed = true;
      result.warning = "the file was replaced: indexed again";
    }
    f = std::move(nf);
  }
  const std::uint64_t size = file_size(f->fd);
  stats.file_bytes = size;
  Index base;
  if (!result.reindexed) {
    std::shared_lock lock(mutex_);
    static_cast<FrameIndex&>(base) = *index_;  // refresh: compared below; copied only to check and extend
  }
  if (base.frames() > 0) {
    std::uint64_t head = 0, last = 0;
    const bool readable = size >= base.end() && content_hashes(f->fd, base, head, last);
    if (!readable || head != base.head_hash || last != base.last_hash) {
      result.reindexed = true;
      result.warning = size < base.end() ? "the file shrank from " + std::to_string(base.end()) + " to " +
                                               std::to_string(size) + " bytes: indexed again"
                                         : "the indexed content changed: indexed again";
      base = Index{};
    }
  }
  const std::filesystem::path cache = cache_path(path_, options_);
  if (allow_cache && base.frames() == 0 && !result.reindexed) {
    FrameIndex cached;
    std::string why;
    std::uint64_t head = 0, last = 0;
    if (!load_index_cache(cache, nucleotides_, cached, why)) {
      stats.cache_note = why;
    } else if (cached.encoding != detect_encoding(f->fd, size, name).encoding) {
      stats.cache_note = "index cache made for a file of another encoding (text / zstd)";
    } else if (size < cached.end() || !content_hashes(f->fd, cached, head, last) ||
               head != cached.head_hash || last != cached.last_hash) {
      stats.cache_note = "index cache stale (file shorter or changed)";
    } else {
      static_cast<FrameIndex&>(base) = std::move(cached);
      stats.cache_loaded = true;
    }
  }
  // A limited pass stops at `limit`; it grows until it holds a whole frame (or reaches the end). What
  // the limit cuts (a header, a line) may look malformed: only a pass to the end of the file throws.
  std::uint64_t limit = size;
  TailIndex tail;
  for (std::uint64_t step = max_bytes;; step *= 2) {
    limit = step > 0 && size - std::min(size, base.end()) > step ? base.end() + step : size;
    try {
      tail = index_tail(f->fd, name, base, limit, nucleotides_, scan ? *scan : *options_.budget,
                        options_.progress);
    } catch (const ParseError&) {
      if (limit == size) throw;
      continue;
    }
    if (limit == size || !tail.added.steps.empty()) break;
  }
  if (limit < size) tail.warning.clear();  // the frame the limit cut is only not indexed yet
  stats.bytes_scanned = tail.scanned;
  const std::size_t before = base.frames();
  if (!tail.added.offsets.empty()) {
    if (!base.offsets.empty()) {
      base.offsets.pop_back();
      base.lines.pop_back();
    }
    base.offsets.insert(base.offsets.end(), tail.added.offsets.begin(), tail.added.offsets.end());
    base.lines.insert(base.lines.end(), tail.added.lines.begin(), tail.added.lines.end());
    base.steps.insert(base.steps.end(), tail.added.steps.begin(), tail.added.steps.end());
  }
  if (base.frames() != before || result.reindexed)
    content_hashes(f->fd, base, base.head_hash, base.last_hash);
  base.encoding = tail.encoding;
  base.tail_warning = tail.warning;
  base.complete = limit == size;
  base.file_bytes = size;
  result.new_frames = base.frames() - before;
  if (!tail.warning.empty()) result.warning += (result.warning.empty() ? "" : "; ") + tail.warning;
  const bool loaded_fresh = stats.cache_loaded && result.new_frames == 0;
  const double t_save = now_s();
  if (options_.use_cache && base.frames() > 0 && !loaded_fresh &&
      (result.new_frames > 0 || result.reindexed) &&
      (last_save_s_ == 0 || result.reindexed || t_save - last_save_s_ > 10 ||
       result.new_frames > before / 16)) {
    if (!save_index_cache(cache, nucleotides_, base))
      stats.cache_note +=
          (stats.cache_note.empty() ? "" : "; ") + std::string("cannot write ") + cache.string();
    last_save_s_ = t_save;
  }
  if (options_.progress) options_.progress(1.0);
  stats.seconds = now_s() - t0;
  if (result.reindexed && before_reindex) before_reindex();
  std::unique_lock lock(mutex_);
  if (result.reindexed) ++generation_;
  *index_ = std::move(base);
  file_ = std::move(f);
  stats_ = stats;
}

RefreshResult TrajectoryStore::refresh(const std::function<void()>& before_reindex, std::uint64_t max_bytes,
                                       parallel::ThreadBudget* scan) {
  RefreshResult r;
  build(false, r, before_reindex, max_bytes, scan);
  return r;
}

bool TrajectoryStore::index_complete() const {
  std::shared_lock lock(mutex_);
  return index_->complete;
}

std::uint64_t TrajectoryStore::file_bytes() const {
  std::shared_lock lock(mutex_);
  return index_->file_bytes;
}

std::size_t TrajectoryStore::frame_count() const {
  std::shared_lock lock(mutex_);
  return index_->frames();
}

std::int64_t TrajectoryStore::step(std::size_t frame) const {
  std::shared_lock lock(mutex_);
  return index_->steps.at(frame);
}

std::string TrajectoryStore::tail_warning() const {
  std::shared_lock lock(mutex_);
  return index_->tail_warning;
}

std::uint64_t TrajectoryStore::indexed_bytes() const {
  std::shared_lock lock(mutex_);
  return index_->end();
}

IndexStats TrajectoryStore::last_stats() const {
  std::shared_lock lock(mutex_);
  return stats_;
}

TrajectoryStore::FrameSpan TrajectoryStore::frame_span(std::size_t frame) const {
  std::shared_lock lock(mutex_);
  if (frame >= index_->frames())
    throw ParseError(
        path_.string(), 0,
        "frame " + std::to_string(frame) + " out of range (" + std::to_string(index_->frames()) + " frames)");
  return {index_->offsets[frame], index_->offsets[frame + 1], index_->lines[frame]};
}

void TrajectoryStore::read_frame_text(std::size_t frame, std::string& text) const {
  read_text(frame, text);
}

TrajectoryStore::FrameSpan TrajectoryStore::read_text(std::size_t frame, std::string& text) const {
  FrameSpan span;
  std::shared_ptr<File> f;
  Encoding encoding = Encoding::kText;
  {
    std::shared_lock lock(mutex_);
    if (frame >= index_->frames())
      throw ParseError(path_.string(), 0,
                       "frame " + std::to_string(frame) + " out of range (" +
                           std::to_string(index_->frames()) + " frames)");
    span = {index_->offsets[frame], index_->offsets[frame + 1], index_->lines[frame]};
    f = file_;
    encoding = index_->encoding;
  }
  if (encoding == Encoding::kZstd) {
    read_zstd_text(f->fd, path_.string(), span.begin, span.end, nucleotides_,
                   static_cast<std::int64_t>(frame), text);
    span.line = 0;
    return span;
  }
  text.resize(span.end - span.begin);
  if (!read_exact(f->fd, span.begin, text.data(), text.size()))
    throw ParseError(path_.string(), span.line,
                     "the file changed while reading it (shrank?): refresh the index",
                     static_cast<std::int64_t>(frame));
  return span;
}

void TrajectoryStore::read_frame(std::size_t frame, Frame& out) const {
  thread_local std::string text;
  const auto span = read_text(frame, text);
  const auto index = static_cast<std::int64_t>(frame);
  if (span.line != 0)
    return parse_frame(text, nucleotides_, FrameSource{path_.string(), span.line, index}, out);
  // A zstd configuration: its lines are numbered from its own start, the file's line is unknown.
  try {
    parse_frame(text, nucleotides_, FrameSource{path_.string(), 1, index}, out);
  } catch (const ParseError& e) {
    throw ParseError(path_.string(), 0,
                     "line " + std::to_string(e.line()) + " of its configuration: " + e.message(), index,
                     e.kind());
  }
}

void TrajectoryStore::validate(const std::function<void(double)>& progress) const {
  const std::size_t n = frame_count();
  std::atomic<std::size_t> done{0};
  std::mutex report;  // one progress call at a time, never less than before; a busy reporter is skipped
  parallel::parallel_for(*options_.budget, n, kValidateFrames, [&](std::size_t begin, std::size_t end) {
    Frame f;
    for (std::size_t i = begin; i < end; ++i) read_frame(i, f);
    done += end - begin;
    std::unique_lock lock(report, std::try_to_lock);
    if (progress && lock.owns_lock()) progress(static_cast<double>(done.load()) / static_cast<double>(n));
  });
  if (progress) progress(1.0);
}

}  // namespace synopset::trajectory
