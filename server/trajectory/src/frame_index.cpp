#include "frame_index.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>

#include "frame_scan.hpp"
#include "synopset/trajectory/hash.hpp"

namespace synopset::trajectory {
namespace {

constexpr std::uint64_t kHeadBytes = 64 * 1024;
constexpr std::uint64_t kSampleBytes = 64 * 1024;  // of the last frame: this much from each end
// One magic per encoding: a cache of a text file can never be taken for one of a zstd file. 02: hash.hpp's hash.
constexpr char kMagic[8] = {'S', 'Y', 'N', 'I', 'D', 'X', '0', '2'};
constexpr char kMagicZstd[8] = {'S', 'Y', 'N', 'I', 'D', 'Z', '0', '2'};

struct CacheHeader {
  char magic[8];
  std::uint64_t nucleotides, frames, head_hash, last_hash, body_hash;
};

bool hash_range(int fd, std::uint64_t begin, std::uint64_t n, Hasher& h) {
  std::unique_ptr<char[]> buf(new char[n ? n : 1]);
  if (!read_exact(fd, begin, buf.get(), n)) return false;
  h.bytes(buf.get(), n);
  return true;
}

std::uint64_t body_hash(const FrameIndex& index) {
  Hasher h;
  h.values(index.offsets);
  h.values(index.lines);
  h.values(index.steps);
  return h.value();
}

}  // namespace

std::uint64_t FrameIndex::head_bytes() const {
  return std::min(kHeadBytes, end());
}

bool content_hashes(int fd, const FrameIndex& index, std::uint64_t& head, std::uint64_t& last) {
  head = 0;
  last = 0;
  if (index.frames() == 0) return true;
  Hasher h_head, h_last;
  if (!hash_range(fd, 0, index.head_bytes(), h_head)) return false;
  head = h_head.value();
  const std::uint64_t b = index.offsets[index.frames() - 1], e = index.end();
  const bool ok = e - b <= 2 * kSampleBytes ? hash_range(fd, b, e - b, h_last)
                                            : hash_range(fd, b, kSampleBytes, h_last) &&
                                                  hash_range(fd, e - kSampleBytes, kSampleBytes, h_last);
  last = h_last.value();
  return ok;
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
