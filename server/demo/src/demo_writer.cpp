#include "synopset/demo/demo_writer.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "layout_files.hpp"
#include "number_format.hpp"
#include "random.hpp"

namespace synopset::demo {
namespace {

constexpr std::size_t kRowBytesMax = 15 * 24 + 2;
constexpr std::size_t kBatchBytes = 8u << 20;
constexpr int kZstdLevel = 3;
// oxDNA's compressed trajectory header: magic `O X D 0x01`, header version 1, level, 2 reserved bytes.
constexpr char kOxdHeader[8] = {'O', 'X', 'D', 0x01, 0x01, kZstdLevel, 0, 0};

class OutFile {
 public:
  explicit OutFile(const std::filesystem::path& p) : path_(p) {
    fd_ = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(p.string() + ": cannot write: " + std::strerror(errno));
  }
  ~OutFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  void write(const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
      const ssize_t k = ::write(fd_, s.data() + done, s.size() - done);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) throw std::runtime_error(path_.string() + ": write failed: " + std::strerror(errno));
      done += static_cast<std::size_t>(k);
    }
    bytes_ += s.size();
  }
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t bytes_ = 0;
};

char* put_vec(char* p, const glm::dvec3& v) {
  p = put_fixed<6>(p, v.x);
  *p++ = ' ';
  p = put_fixed<6>(p, v.y);
  *p++ = ' ';
  p = put_fixed<6>(p, v.z);
  return p;
}

void write_topology(const std::filesystem::path& path, const Tile& tile) {
  std::string s = std::to_string(tile.size()) + " " + std::to_string(tile.strands().size()) + "\n";
  for (const auto& [first, length] : tile.strands())
    for (std::int32_t k = 0; k < length; ++k) {
      const std::int32_t i = first + k;  // rows run 3'->5': n3 is the previous row, n5 the next
      s += std::to_string(tile.strand_of()[static_cast<std::size_t>(i)] + 1) + " " +
           tile.bases()[static_cast<std::size_t>(i)] + " " + std::to_string(k > 0 ? i - 1 : -1) + " " +
           std::to_string(k + 1 < length ? i + 1 : -1) + "\n";
    }
  OutFile(path).write(s);
}

void write_pairs(const std::filesystem::path& path, const Tile& tile) {
  std::string s;
  for (std::size_t i = 0; i < tile.size(); ++i) {
    const std::int32_t j = tile.partner()[i];
    if (j > static_cast<std::int32_t>(i)) s += std::to_string(i) + " " + std::to_string(j) + "\n";
  }
  OutFile(path).write(s);
}

std::string kind_name(Kind k) {
  return k == Kind::kAssembly ? "assembly" : "disassembly";
}

// Appends frame f to out: its text, or (compress) its text as one zstd frame.
void append_frame(const Script& script, std::size_t f, const DemoOptions& o, std::string& out) {
  if (!o.compress) return append_frame_text(script, f, o, out);
  struct CCtx {
    ZSTD_CCtx* ctx = ZSTD_createCCtx();
    ~CCtx() { ZSTD_freeCCtx(ctx); }
  };
  thread_local CCtx c;
  thread_local std::string text;
  text.clear();
  append_frame_text(script, f, o, text);
  const std::size_t at = out.size();
  out.resize(at + ZSTD_compressBound(text.size()));
  const std::size_t n =
      ZSTD_compressCCtx(c.ctx, out.data() + at, out.size() - at, text.data(), text.size(), kZstdLevel);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(at + n);
}

void write_manifest(const std::filesystem::path& path, const DemoOptions& o, const Tile& tile) {
  const std::string name = "SynopSet demo: origami-like tile " + kind_name(o.kind) + ", " +
                           std::to_string(tile.size()) + " nt, " + std::to_string(o.frames) +
                           " frames, seed " + std::to_string(o.seed);
  std::string s = "{\n  \"name\": \"" + name + "\",\n  \"topology\": \"" + kTopologyFile +
                  "\",\n  \"trajectory\": \"" + (o.compress ? kCompressedTrajectoryFile : kTrajectoryFile) +
                  "\",\n  \"design\": \"" + kPairsFile + "\",\n  \"layout2d\": \"" + kLayout2dFile +
                  "\",\n  \"layout3d\": \"" + kLayout3dFile + "\",\n  \"model\": \"oxdna2\"\n}\n";
  OutFile(path).write(s);
}

}  // namespace

void append_frame_text(const Script& script, std::size_t f, const DemoOptions& o, std::string& out) {
  thread_local std::vector<Nucleotide> nts;
  double attached = 0;
  script.frame(f, nts, attached);
  Random rng(script.seed(), f, 0xe0e0e0e0ull);
  const double u = -0.1 - 1.45 * attached + 0.01 * rng.normal(), k = 0.145 + 0.003 * rng.normal();
  // Format into a per-thread scratch buffer, then append only the bytes written (resizing `out` to the
  // worst case would zero-fill 2.5x the output).
  thread_local std::vector<char> scratch;
  scratch.resize(std::max(scratch.size(), 256 + nts.size() * kRowBytesMax));
  char* const begin = scratch.data();
  char* p = begin;
  const char* t = "t = ";
  p = std::copy(t, t + 4, p);
  p = put_uint(p, o.first_step + o.step_interval * f);
  const std::string b = "\nb = " + std::to_string(static_cast<long long>(script.box())) + " " +
                        std::to_string(static_cast<long long>(script.box())) + " " +
                        std::to_string(static_cast<long long>(script.box())) + "\nE = ";
  p = std::copy(b.begin(), b.end(), p);
  p = put_fixed<8>(p, u + k);
  *p++ = ' ';
  p = put_fixed<8>(p, u);
  *p++ = ' ';
  p = put_fixed<8>(p, k);
  *p++ = '\n';
  for (std::size_t i = 0; i < nts.size(); ++i) {
    p = put_vec(p, nts[i].r);
    *p++ = ' ';
    p = put_vec(p, nts[i].a1);
    *p++ = ' ';
    p = put_vec(p, nts[i].a3);
    Random vr(script.seed(), f, i + 0x5bd1e995ull);  // velocities and angular momenta: noise
    for (int c = 0; c < 6; ++c) {
      *p++ = ' ';
      p = put_fixed<4>(p, (c < 3 ? 0.1 : 0.05) * vr.normal());
    }
    *p++ = '\n';
  }
  out.append(begin, static_cast<std::size_t>(p - begin));
}

DemoResult write_demo(const std::filesystem::path& out_dir, const DemoOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::create_directories(out_dir);
  std::filesystem::remove(out_dir / kManifestFile);
  const Tile tile(o.nucleotides);
  const Script script(tile, o.frames, o.kind, o.seed);
  write_topology(out_dir / kTopologyFile, tile);
  write_pairs(out_dir / kPairsFile, tile);
  write_layouts(out_dir / kLayout2dFile, out_dir / kLayout3dFile, tile);
  const std::filesystem::path traj_path =
      out_dir / (o.compress ? kCompressedTrajectoryFile : kTrajectoryFile);
  OutFile traj(traj_path);
  if (o.compress) traj.write(std::string(kOxdHeader, sizeof kOxdHeader));
  const std::size_t per_batch = std::max<std::size_t>(1, kBatchBytes / (tile.size() * 140 + 200));
  // One batch per worker at a time, written in frame order.
  std::vector<std::string> bufs(static_cast<std::size_t>(o.budget->threads()));
  for (std::size_t base = 0; base < o.frames; base += per_batch * bufs.size()) {
    parallel::parallel_for(*o.budget, bufs.size(), 1, [&](std::size_t t, std::size_t) {
      bufs[t].clear();
      const std::size_t from = base + t * per_batch, to = std::min(o.frames, from + per_batch);
      for (std::size_t f = from; f < to; ++f) append_frame(script, f, o, bufs[t]);
    });
    for (const auto& b : bufs) traj.write(b);
    if (o.progress) o.progress(std::min(1.0, static_cast<double>(base + per_batch * bufs.size()) / o.frames));
  }
  write_manifest(out_dir / kManifestFile, o, tile);
  DemoResult r;
  r.nucleotides = tile.size();
  r.strands = tile.strands().size();
  r.frames = o.frames;
  r.trajectory_bytes = traj.bytes();
  r.trajectory = traj_path;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace synopset::demo
