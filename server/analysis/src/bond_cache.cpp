#include "bond_cache.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "synopset/trajectory/hash.hpp"

namespace synopset::analysis::detail {
namespace {
using trajectory::Hasher;

constexpr char kMagic[8] = {'S', 'Y', 'N', 'B', 'O', 'N', 'D', '1'};
constexpr std::uint32_t kVersion = 3;  // 2: payload checksum; 3: pairs decided with oxDNA's f4 meshes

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
      !get(in, h.head_hash) || !get(in, h.last_hash) || !get(in, h.steps_hash) || !get(in, h.payload_hash))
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

/// Checks every count against its strand's length and files the frames into `counts`.
bool apply_payload(const CacheHeader& h, const std::vector<char>& raw,
                   const trajectory::TrajectoryStore& store, const std::vector<std::uint32_t>& lengths,
                   CountStore& counts, std::string& why) {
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
  std::vector<std::uint32_t> row[3];
  for (auto& r : row) r.resize(s);
  for (std::size_t f = 0; f < h.frames; ++f) {
    for (int w = 0; w < 3; ++w)
      for (std::size_t k = 0; k < s; ++k) row[w][k] = value_at(raw, h.narrow, w * n + f * s + k);
    counts.write(f, store.step(f), row[0].data(), row[1].data(), row[2].data());
  }
  return true;
}

CacheLoad load_checked(const std::filesystem::path& path, std::uint64_t key,
                       const trajectory::TrajectoryStore& store, const std::vector<std::uint32_t>& lengths,
                       CountStore& counts) {
  CacheLoad r;
  std::ifstream in(path, std::ios::binary);
  CacheHeader h;
  if (!in) {
    r.why = "no cache file";
  } else if (!read_header(in, h)) {
    r.why = "not a SynopBond cache of this version";
  } else if (h.key != key || h.strands != counts.strands() || h.strands != lengths.size() ||
             h.narrow != counts.narrow()) {
    r.why = "cache of other inputs or settings";
  } else if (!still_fresh(h, store)) {
    r.why = "cache stale (trajectory shorter or changed)";
  } else {
    std::vector<char> raw(3 * h.frames * h.strands * (h.narrow ? 2 : 4));
    r.corrupt = true;
    if (!in.read(raw.data(), static_cast<std::streamsize>(raw.size())) || in.peek() != EOF) {
      r.why = "cache damaged: the file has the wrong length";
    } else if (bytes_hash(raw) != h.payload_hash) {
      r.why = "cache damaged: payload checksum mismatch";
    } else if (apply_payload(h, raw, store, lengths, counts, r.why)) {
      r.frames = h.frames;
      r.corrupt = false;
      r.head_hash = h.head_hash;
      r.last_hash = h.last_hash;
    }
  }
  return r;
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

bool write_file(const std::filesystem::path& tmp, const CacheHeader& h, const CountStore& counts) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out.write(kMagic, 8);
  put(out, kVersion);
  put(out, static_cast<std::uint32_t>(counts.narrow()));
  const std::vector<char> raw = payload_bytes(counts, h.frames);
  for (std::uint64_t v :
       {h.key, h.strands, h.frames, h.head_hash, h.last_hash, h.steps_hash, bytes_hash(raw)})
    put(out, v);
  out.write(raw.data(), static_cast<std::streamsize>(raw.size()));
  return static_cast<bool>(out.flush());
}

}  // namespace

CacheLoad load_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                          const trajectory::TrajectoryStore& store,
                          const std::vector<std::uint32_t>& strand_lengths, CountStore& counts) {
  try {
    return load_checked(path, key, store, strand_lengths, counts);
  } catch (const std::exception& e) {  // e.g. the store shrank while we read its steps
    CacheLoad r;
    r.why = std::string("cache not read: ") + e.what();
    return r;
  }
}

bool save_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                     const trajectory::TrajectoryStore& store, std::uint64_t generation,
                     const CountStore& counts, std::size_t frames, std::uint64_t head_hash,
                     std::uint64_t last_hash) noexcept {
  if (frames == 0) return true;
  try {
    CacheHeader h;
    h.key = key;
    h.strands = counts.strands();
    h.frames = frames;
    h.head_hash = head_hash;
    h.last_hash = last_hash;
    if (store.generation() != generation || frames > store.frame_count()) return false;
    h.steps_hash = steps_hash(store, frames);
    // Re-indexed while we read the steps: they may describe other content than the counts.
    if (store.generation() != generation) return false;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
    if (!write_file(tmp, h, counts)) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) std::filesystem::remove(tmp, ec);
    return !ec;
  } catch (...) {  // a cache is an optimisation: failing to write one never stops the caller
    return false;
  }
}

}  // namespace synopset::analysis::detail
