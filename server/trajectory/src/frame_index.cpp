#include "frame_index.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>

#include "frame_scan.hpp"

namespace synopset::trajectory {
namespace {

constexpr std::uint64_t kHeadBytes = 64 * 1024;
constexpr std::uint64_t kSampleBytes = 64 * 1024;  // of the last frame: this much from each end
// One magic per encoding: a cache of a text file can never be taken for one of a zstd file.
constexpr char kMagic[8] = {'S', 'Y', 'N', 'I', 'D', 'X', '0', '1'};
constexpr char kMagicZstd[8] = {'S', 'Y', 'N', 'I', 'D', 'Z', '0', '1'};

struct CacheHeader {
  char magic[8];
  std::uint64_t nucleotides, frames, head_hash, last_hash, body_hash;
};

bool hash_range(int fd, std::uint64_t begin, std::uint64_t n, std::uint64_t& h) {
  std::unique_ptr<char[]> buf(new char[n ? n : 1]);
  if (!read_exact(fd, begin, buf.get(), n)) return false;
  h = hash_bytes(buf.get(), n, h);
  return true;
}

template <class T>
std::uint64_t hash_vector(const std::vector<T>& v, std::uint64_t seed) {
  return hash_bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T), seed);
}

std::uint64_t body_hash(const FrameIndex& index) {
  return hash_vector(index.steps, hash_vector(index.lines, hash_vector(index.offsets, 1)));
}

}  // namespace

std::uint64_t FrameIndex::head_bytes() const {
  return std::min(kHeadBytes, end());
}

std::uint64_t hash_bytes(const char* data, std::size_t n, std::uint64_t seed) {
  // Word-at-a-time multiply-xorshift: about 8 GB/s, enough to tell changed content apart.
  std::uint64_t h = seed ^ (n * 0xff51afd7ed558ccdull);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + i, 8);
    h = (h ^ w) * 0x9fb21c651e98df25ull;
    h ^= h >> 29;
  }
  for (; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 0x100000001b3ull;
  h ^= h >> 32;
  return h * 0xc4ceb9fe1a85ec53ull;
}

bool content_hashes(int fd, const FrameIndex& index, std::uint64_t& head, std::uint64_t& last) {
  head = 0;
  last = 0;
  if (index.frames() == 0) return true;
  if (!hash_range(fd, 0, index.head_bytes(), head)) return false;
  const std::uint64_t b = index.offsets[index.frames() - 1], e = index.end();
  if (e - b <= 2 * kSampleBytes) return hash_range(fd, b, e - b, last);
  return hash_range(fd, b, kSampleBytes, last) && hash_range(fd, e - kSampleBytes, kSampleBytes, last);
}

bool load_index_cache(const std::filesystem::path& file, std::uint64_t nucleotides, FrameIndex& out,
                      std::string& why) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    why = "no index cache";
    return false;
  }
  CacheHeader h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h) ||
      (std::memcmp(h.magic, kMagic, 8) != 0 && std::memcmp(h.magic, kMagicZstd, 8) != 0)) {
    why = "index cache unreadable or of another version";
    return false;
  }
  if (h.nucleotides != nucleotides || h.frames == 0 || h.frames > (std::uint64_t{1} << 36)) {
    why = "index cache made for another topology size";
    return false;
  }
  FrameIndex idx;
  idx.offsets.resize(h.frames + 1);
  idx.lines.resize(h.frames + 1);
  idx.steps.resize(h.frames);
  in.read(reinterpret_cast<char*>(idx.offsets.data()), static_cast<std::streamsize>(idx.offsets.size() * 8));
  in.read(reinterpret_cast<char*>(idx.lines.data()), static_cast<std::streamsize>(idx.lines.size() * 8));
  in.read(reinterpret_cast<char*>(idx.steps.data()), static_cast<std::streamsize>(idx.steps.size() * 8));
  if (!in || body_hash(idx) != h.body_hash) {
    why = "index cache truncated or corrupt";
    return false;
  }
  idx.head_hash = h.head_hash;
  idx.last_hash = h.last_hash;
  idx.encoding = std::memcmp(h.magic, kMagicZstd, 8) == 0 ? Encoding::kZstd : Encoding::kText;
  out = std::move(idx);
  return true;
}

bool save_index_cache(const std::filesystem::path& file, std::uint64_t nucleotides, const FrameIndex& index) {
  if (index.frames() == 0) return false;
  CacheHeader h{};
  std::memcpy(h.magic, index.encoding == Encoding::kZstd ? kMagicZstd : kMagic, 8);
  h.nucleotides = nucleotides;
  h.frames = index.frames();
  h.head_hash = index.head_hash;
  h.last_hash = index.last_hash;
  h.body_hash = body_hash(index);
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(reinterpret_cast<const char*>(index.offsets.data()),
              static_cast<std::streamsize>(index.offsets.size() * 8));
    out.write(reinterpret_cast<const char*>(index.lines.data()),
              static_cast<std::streamsize>(index.lines.size() * 8));
    out.write(reinterpret_cast<const char*>(index.steps.data()),
              static_cast<std::streamsize>(index.steps.size() * 8));
    if (!out.flush()) {
      out.close();
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

}  // namespace synopset::trajectory
