#include "bond_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "synopset/trajectory/hash.hpp"

namespace synopset::analysis::detail {
namespace {
using trajectory::Hasher;

constexpr char kMagic[8] = {'S', 'Y', 'N', 'B', 'O', 'N', 'D', '1'};
// 2: payload checksum; 3: pairs decided with oxDNA's f4 meshes; 4: the per-nucleotide store
constexpr std::uint32_t kVersion = 4;
constexpr std::uint64_t kHeaderBytes = 96;
constexpr std::uint64_t kChunksHashAt = 88;

template <class T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::ifstream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

}  // namespace

bool frame_bytes_hash(const trajectory::TrajectoryStore& store, std::size_t frame, std::uint64_t& out) {
  trajectory::TrajectoryStore::FrameSpan span;
  try {
    span = store.frame_span(frame);  // throws when the store has shrunk below `frame`
  } catch (const std::exception&) {
    return false;
  }
  const int fd = ::open(store.path().c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  std::vector<char> buf(1 << 20);
  Hasher h;
  bool ok = true;
  for (std::uint64_t pos = span.begin; pos < span.end && ok;) {
    const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(buf.size(), span.end - pos));
    const ssize_t got = ::pread(fd, buf.data(), want, static_cast<off_t>(pos));
    if (got <= 0) ok = false;
    if (ok) {
      h.bytes(buf.data(), static_cast<std::size_t>(got));
      pos += static_cast<std::uint64_t>(got);
    }
  }
  ::close(fd);
  out = h.value();
  return ok;
}

std::uint64_t steps_hash(const trajectory::TrajectoryStore& store, std::size_t frames) {
  Hasher h;
  for (std::size_t f = 0; f < frames; ++f) h.word(static_cast<std::uint64_t>(store.step(f)));
  return h.value();
}

namespace {

bool read_header(std::ifstream& in, CacheHeader& h) {
  char magic[8];
  std::uint32_t version = 0, narrow = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0 || !get(in, version) || version != kVersion ||
      !get(in, narrow) || !get(in, h.key) || !get(in, h.strands) || !get(in, h.frames) ||
      !get(in, h.head_hash) || !get(in, h.last_hash) || !get(in, h.steps_hash) || !get(in, h.payload_hash) ||
      !get(in, h.nucleotides) || !get(in, h.chunk_frames) || !get(in, h.chunks_hash))
    return false;
  h.narrow = narrow != 0;
  return true;
}

bool still_fresh(const CacheHeader& h, const trajectory::TrajectoryStore& store) {
  std::uint64_t head = 0, last = 0;
  return h.frames > 0 && h.frames <= store.frame_count() && frame_bytes_hash(store, 0, head) &&
         frame_bytes_hash(store, h.frames - 1, last) && head == h.head_hash && last == h.last_hash &&
         steps_hash(store, h.frames) == h.steps_hash;
}

std::uint64_t bytes_hash(const std::vector<char>& raw) {
  Hasher h;
  h.bytes(raw.data(), raw.size());
  return h.value();
}

std::uint32_t value_at(const std::vector<char>& raw, bool narrow, std::size_t i) {
  if (narrow) {
    std::uint16_t v;
    std::memcpy(&v, raw.data() + i * 2, 2);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, raw.data() + i * 4, 4);
  return v;
}

/// Checks every count against its strand's length and makes room for the frames in `counts`.
bool payload_fits(const CacheHeader& h, const std::vector<char>& raw,
                  const std::vector<std::uint32_t>& lengths, CountStore& counts, std::string& why) {
  const std::size_t s = h.strands, n = h.frames * s;
  for (int w = 0; w < 3; ++w)
    for (std::size_t i = 0; i < n; ++i)
      if (value_at(raw, h.narrow, static_cast<std::size_t>(w) * n + i) > lengths[i % s]) {
        why = "cache damaged: frame " + std::to_string(i / s) + " strand " + std::to_string(i % s + 1) +
              " counts more nucleotides than the strand has";
        return false;
      }
  if (!counts.grow(h.frames)) {
    why = "too many frames";
    return false;
  }
  return true;
}

/// Files the frames of a payload that fits into `counts`.
void file_payload(const CacheHeader& h, const std::vector<char>& raw,
                  const trajectory::TrajectoryStore& store, CountStore& counts) {
  const std::size_t s = h.strands, n = h.frames * s;
  std::vector<std::uint32_t> row[3];
  for (auto& r : row) r.resize(s);
  for (std::size_t f = 0; f < h.frames; ++f) {
    for (int w = 0; w < 3; ++w)
      for (std::size_t k = 0; k < s; ++k) row[w][k] = value_at(raw, h.narrow, w * n + f * s + k);
    counts.write(f, store.step(f), row[0].data(), row[1].data(), row[2].data());
  }
}

std::uint64_t chunk_section_bytes(const CacheHeader& h) {
  return (h.frames + h.chunk_frames - 1) / h.chunk_frames * 4 * h.nucleotides;
}

/// The payload and chunks of a header that fits: false with `why` (and `corrupt`) when damaged.
bool read_payload(std::ifstream& in, int fd, const CacheHeader& h, const OccupancyStore& occupancy,
                  std::vector<char>& raw, CacheLoad& r) {
  raw.resize(3 * h.frames * h.strands * (h.narrow ? 2 : 4));
  struct stat st {};
  r.corrupt = true;
  if (!in.read(raw.data(), static_cast<std::streamsize>(raw.size())) || ::fstat(fd, &st) != 0 ||
      static_cast<std::uint64_t>(st.st_size) != kHeaderBytes + raw.size() + chunk_section_bytes(h)) {
    r.why = "cache damaged: the file has the wrong length";
    return false;
  }
  if (bytes_hash(raw) != h.payload_hash) {
    r.why = "cache damaged: payload checksum mismatch";
    return false;
  }
  return occupancy.check_file(fd, kHeaderBytes + raw.size(), h.frames, h.chunks_hash, r.why);
}

// Reads the file through one descriptor (the stream reopens it through /proc), so that the chunks the
// occupancy store reads later are those of the file checked here, whatever replaces the path.
CacheLoad load_checked(const std::filesystem::path& path, std::uint64_t key,
                       const trajectory::TrajectoryStore& store, const std::vector<std::uint32_t>& lengths,
                       CountStore& counts, OccupancyStore& occupancy) {
  CacheLoad r;
  struct Descriptor {
    int fd;
    ~Descriptor() {
      if (fd >= 0) ::close(fd);
    }
  } owned{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  const int fd = owned.fd;
  std::ifstream in;
  if (fd >= 0) in.open("/proc/self/fd/" + std::to_string(fd), std::ios::binary);
  CacheHeader h;
  std::vector<char> raw;
  if (!in) {
    r.why = "no cache file";
  } else if (!read_header(in, h)) {
    r.why = "not a SynopBond cache of this version";
  } else if (h.key != key || h.strands != counts.strands() || h.strands != lengths.size() ||
             h.narrow != counts.narrow() || h.nucleotides != occupancy.nucleotides() ||
             h.chunk_frames != occupancy.chunk_frames()) {
    r.why = "cache of other inputs or settings";
  } else if (!still_fresh(h, store)) {
    r.why = "cache stale (trajectory shorter or changed)";
  } else if (read_payload(in, fd, h, occupancy, raw, r) && payload_fits(h, raw, lengths, counts, r.why)) {
    owned.fd = -1;  // use_file takes it
    if (occupancy.use_file(fd, kHeaderBytes + raw.size(), h.frames)) {
      file_payload(h, raw, store, counts);
      r.frames = h.frames;
      r.corrupt = false;
      r.head_hash = h.head_hash;
      r.last_hash = h.last_hash;
      return r;
    }
    r.why = "cache not read: its per-nucleotide store cannot be read";
  }
  return r;
}

std::size_t payload_bytes_size(const CountStore& counts, std::size_t frames) {
  return 3 * frames * counts.strands() * (counts.narrow() ? 2 : 4);
}

/// The three count columns (bonded, correct, inter) of frames [0, frames), as stored in the file.
std::vector<char> payload_bytes(const CountStore& counts, std::size_t frames) {
  const std::size_t width = counts.narrow() ? 2 : 4, strands = counts.strands();
  std::vector<char> raw(3 * frames * strands * width);
  char* p = raw.data();
  for (int w = 0; w < 3; ++w)
    for (std::size_t f = 0; f < frames; ++f)
      for (std::size_t s = 0; s < strands; ++s, p += width) {
        const std::uint32_t v = counts.get(f, s, w);
        const std::uint16_t v16 = static_cast<std::uint16_t>(v);
        std::memcpy(p, counts.narrow() ? static_cast<const void*>(&v16) : static_cast<const void*>(&v),
                    width);
      }
  return raw;
}

bool write_file(const std::filesystem::path& tmp, const CacheHeader& h, const CountStore& counts,
                const OccupancyStore& occupancy) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out.write(kMagic, 8);
  put(out, kVersion);
  put(out, static_cast<std::uint32_t>(counts.narrow()));
  const std::vector<char> raw = payload_bytes(counts, h.frames);
  for (std::uint64_t v : {h.key, h.strands, h.frames, h.head_hash, h.last_hash, h.steps_hash, bytes_hash(raw),
                          h.nucleotides, h.chunk_frames, std::uint64_t{0}})
    put(out, v);
  out.write(raw.data(), static_cast<std::streamsize>(raw.size()));
  Hasher chunks;
  if (!occupancy.write_chunks(out, h.frames, chunks)) return false;
  out.seekp(static_cast<std::streamoff>(kChunksHashAt));
  put(out, chunks.value());
  return static_cast<bool>(out.flush());
}

}  // namespace

CacheLoad load_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                          const trajectory::TrajectoryStore& store,
                          const std::vector<std::uint32_t>& strand_lengths, CountStore& counts,
                          OccupancyStore& occupancy) {
  try {
    return load_checked(path, key, store, strand_lengths, counts, occupancy);
  } catch (const std::exception& e) {  // e.g. the store shrank while we read its steps
    CacheLoad r;
    r.why = std::string("cache not read: ") + e.what();
    return r;
  }
}

bool save_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                     const trajectory::TrajectoryStore& store, std::uint64_t generation,
                     const CountStore& counts, OccupancyStore& occupancy, std::size_t frames,
                     std::uint64_t head_hash, std::uint64_t last_hash) noexcept {
  if (frames == 0) return true;
  try {
    CacheHeader h;
    h.key = key;
    h.strands = counts.strands();
    h.frames = frames;
    h.head_hash = head_hash;
    h.last_hash = last_hash;
    h.nucleotides = occupancy.nucleotides();
    h.chunk_frames = occupancy.chunk_frames();
    if (store.generation() != generation || frames > store.frame_count()) return false;
    h.steps_hash = steps_hash(store, frames);
    // Re-indexed while we read the steps: they may describe other content than the counts.
    if (store.generation() != generation) return false;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
    if (!write_file(tmp, h, counts, occupancy)) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);  // the file as written, before the rename
    if (fd >= 0) std::filesystem::rename(tmp, path, ec);
    if (fd < 0 || ec) {
      if (fd >= 0) ::close(fd);
      std::filesystem::remove(tmp, ec);
      return false;
    }
    occupancy.use_file(fd, kHeaderBytes + payload_bytes_size(counts, frames), frames);
    return true;
  } catch (...) {  // a cache is an optimisation: failing to write one never stops the caller
    return false;
  }
}

}  // namespace synopset::analysis::detail
