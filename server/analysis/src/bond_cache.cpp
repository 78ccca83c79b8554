#include "bond_cache.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "hash.hpp"

namespace synopset::analysis::detail {
namespace {

constexpr char kMagic[8] = {'S', 'Y', 'N', 'B', 'O', 'N', 'D', '1'};
constexpr std::uint32_t kVersion = 2;  // 2: pairs decided with oxDNA's f4 meshes (issue 15)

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
  const auto span = store.frame_span(frame);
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

std::size_t load_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                            const trajectory::TrajectoryStore& store, CountStore& counts, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "no cache file";
    return 0;
  }
  char magic[8];
  std::uint32_t version = 0, narrow = 0;
  CacheHeader h;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0 || !get(in, version) || version != kVersion ||
      !get(in, narrow) || !get(in, h.key) || !get(in, h.strands) || !get(in, h.frames) ||
      !get(in, h.head_hash) || !get(in, h.last_hash) || !get(in, h.steps_hash)) {
    why = "not a SynopBond cache of this version";
    return 0;
  }
  if (h.key != key || h.strands != counts.strands() || (narrow != 0) != counts.narrow()) {
    why = "cache of other inputs or settings";
    return 0;
  }
  std::uint64_t head = 0, last = 0;
  if (h.frames == 0 || h.frames > store.frame_count() || !frame_bytes_hash(store, 0, head) ||
      !frame_bytes_hash(store, h.frames - 1, last) || head != h.head_hash || last != h.last_hash ||
      steps_hash(store, h.frames) != h.steps_hash) {
    why = "cache stale (trajectory shorter or changed)";
    return 0;
  }
  const std::size_t s = h.strands, n = h.frames * s;
  const std::size_t width = narrow ? 2 : 4;
  std::vector<char> raw(3 * n * width);
  if (!in.read(raw.data(), static_cast<std::streamsize>(raw.size()))) {
    why = "cache file truncated";
    return 0;
  }
  if (!counts.grow(h.frames)) {
    why = "too many frames";
    return 0;
  }
  const auto value = [&](int w, std::size_t i) -> std::uint32_t {
    const char* p = raw.data() + (static_cast<std::size_t>(w) * n + i) * width;
    if (narrow) {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  };
  std::vector<std::uint32_t> row[3];
  for (auto& r : row) r.resize(s);
  for (std::size_t f = 0; f < h.frames; ++f) {
    for (int w = 0; w < 3; ++w)
      for (std::size_t k = 0; k < s; ++k) row[w][k] = value(w, f * s + k);
    counts.write(f, store.step(f), row[0].data(), row[1].data(), row[2].data());
  }
  return h.frames;
}

bool save_bond_cache(const std::filesystem::path& path, std::uint64_t key,
                     const trajectory::TrajectoryStore& store, const CountStore& counts, std::size_t frames) {
  if (frames == 0) return true;
  CacheHeader h;
  h.key = key;
  h.strands = counts.strands();
  h.frames = frames;
  if (!frame_bytes_hash(store, 0, h.head_hash) || !frame_bytes_hash(store, frames - 1, h.last_hash))
    return false;
  h.steps_hash = steps_hash(store, frames);
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(kMagic, 8);
    put(out, kVersion);
    put(out, static_cast<std::uint32_t>(counts.narrow()));
    for (std::uint64_t v : {h.key, h.strands, h.frames, h.head_hash, h.last_hash, h.steps_hash}) put(out, v);
    const std::size_t width = counts.narrow() ? 2 : 4;
    std::vector<char> column(frames * h.strands * width);
    for (int w = 0; w < 3; ++w) {
      char* p = column.data();
      for (std::size_t f = 0; f < frames; ++f)
        for (std::size_t s = 0; s < h.strands; ++s, p += width) {
          const std::uint32_t v = counts.get(f, s, w);
          const std::uint16_t v16 = static_cast<std::uint16_t>(v);
          std::memcpy(p, counts.narrow() ? static_cast<const void*>(&v16) : static_cast<const void*>(&v),
                      width);
        }
      out.write(column.data(), static_cast<std::streamsize>(column.size()));
    }
    if (!out.flush()) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

}  // namespace synopset::analysis::detail
