#include "zstd_frames.hpp"

#include <zstd.h>
#include <zstd_errors.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <memory>
#include <system_error>
#include <vector>

#include "frame_scan.hpp"
#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::trajectory {
namespace {

constexpr unsigned char kOxdMagic[4] = {'O', 'X', 'D', 0x01};
constexpr std::uint64_t kOxdHeaderBytes = 8;
constexpr std::size_t kChunk = std::size_t{8} << 20;  // bytes per pread of the boundary walk
constexpr std::size_t kStepOutput = 4096;             // decompressed bytes looked at for `t = STEP`
constexpr std::size_t kFramesPerTask = 64;            // steps decoded by one parallel_for chunk

std::uint32_t le32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t{u[0]} | std::uint32_t{u[1]} << 8 | std::uint32_t{u[2]} << 16 |
         std::uint32_t{u[3]} << 24;
}

bool skippable(const char* p) {
  return (le32(p) & ZSTD_MAGIC_SKIPPABLE_MASK) == ZSTD_MAGIC_SKIPPABLE_START;
}

// The largest configuration text we decompress: generous for 15 columns of long numbers.
std::size_t max_text_bytes(std::size_t nucleotides) {
  return (std::size_t{64} << 10) + nucleotides * 1024;
}

struct DCtx {
  ZSTD_DCtx* ctx = ZSTD_createDCtx();
  ~DCtx() { ZSTD_freeDCtx(ctx); }
};

ZSTD_DCtx* thread_dctx() {
  thread_local DCtx d;
  ZSTD_DCtx_reset(d.ctx, ZSTD_reset_session_only);
  return d.ctx;
}

// Decompresses the zstd frames of `src` into `text` (replaced), at most `limit` bytes. Empty on success,
// else why not.
std::string decompress(const char* src, std::size_t n, std::size_t limit, std::string& text) {
  ZSTD_DCtx* d = thread_dctx();
  ZSTD_inBuffer in{src, n, 0};
  text.resize(std::min(limit, std::max<std::size_t>(n * 4, 4096)));
  std::size_t used = 0;
  std::size_t ret = 1;
  while (in.pos < in.size || ret != 0) {
    if (used == text.size()) {
      if (text.size() >= limit) return "decompresses to more than " + std::to_string(limit) + " bytes";
      text.resize(std::min(limit, text.size() * 2));
    }
    ZSTD_outBuffer out{text.data() + used, text.size() - used, 0};
    ret = ZSTD_decompressStream(d, &out, &in);
    if (ZSTD_isError(ret)) return std::string("corrupt zstd data (") + ZSTD_getErrorName(ret) + ")";
    used += out.pos;
    if (in.pos == in.size && ret != 0 && out.pos < out.size) return "the zstd frame ends early (corrupt)";
  }
  text.resize(used);
  return {};
}

// The step of the configuration that starts the zstd frame at src: decompresses only up to the end of its
// first non-blank line. False when that line cannot be decoded or is not `t = STEP`.
bool decode_step(const char* src, std::size_t n, std::int64_t& step) {
  ZSTD_DCtx* d = thread_dctx();
  ZSTD_inBuffer in{src, n, 0};
  char buf[kStepOutput];
  std::size_t used = 0;
  while (used < sizeof buf) {
    ZSTD_outBuffer out{buf + used, sizeof buf - used, 0};
    const std::size_t ret = ZSTD_decompressStream(d, &out, &in);
    if (ZSTD_isError(ret)) return false;
    used += out.pos;
    std::size_t b = 0;
    while (b < used && (buf[b] == ' ' || buf[b] == '\t' || buf[b] == '\r' || buf[b] == '\n')) ++b;
    if (const void* nl = std::memchr(buf + b, '\n', used - b); nl != nullptr)
      return parse_step_line(
          std::string_view(buf + b, static_cast<std::size_t>(static_cast<const char*>(nl) - buf) - b), step);
    if (ret == 0 || (out.pos == 0 && in.pos == in.size)) break;
  }
  return false;
}

// Whether a configuration's text holds a second `t =` header line after its first.
bool second_header(const std::string& text) {
  std::int64_t unused = 0;
  bool first = true;
  for (std::size_t i = 0; i < text.size();) {
    std::size_t e = text.find('\n', i);
    if (e == std::string::npos) e = text.size();
    const std::string_view line(text.data() + i, e - i);
    if (parse_step_line(line, unused)) {
      if (!first) return true;
      first = false;
    }
    i = e + 1;
  }
  return false;
}

struct Found {
  std::uint64_t offset = 0;      // file offset of the zstd frame
  std::size_t at = 0, size = 0;  // in the buffer
  std::int64_t step = 0;
  bool step_ok = false;
};

// Decodes the steps of `found` (all inside buf) on `budget`.
void decode_steps(const char* buf, std::vector<Found>& found, parallel::ThreadBudget& budget) {
  parallel::parallel_for(budget, found.size(), kFramesPerTask, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
      found[i].step_ok = decode_step(buf + found[i].at, found[i].size, found[i].step);
  });
}

}  // namespace

FileEncoding detect_encoding(int fd, std::uint64_t size, const std::string& file) {
  char head[kOxdHeaderBytes] = {};
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size, kOxdHeaderBytes));
  if (n < 4 || !read_exact(fd, 0, head, n)) return {};
  if (std::memcmp(head, kOxdMagic, 4) == 0) {
    if (n < kOxdHeaderBytes) return {Encoding::kZstd, kOxdHeaderBytes};  // the header is being written
    if (head[4] != 1)
      throw ParseError(file, 0,
                       "oxDNA compressed trajectory of header version " +
                           std::to_string(static_cast<unsigned char>(head[4])) + " (only version 1 is read)");
    return {Encoding::kZstd, kOxdHeaderBytes};
  }
  if (le32(head) == ZSTD_MAGICNUMBER || skippable(head)) return {Encoding::kZstd, 0};
  return {};
}

TailIndex index_zstd_tail(int fd, const std::string& file, const FrameIndex& index, std::uint64_t data_begin,
                          std::uint64_t size, std::size_t nucleotides, parallel::ThreadBudget& budget,
                          const std::function<void(double)>& progress) {
  TailIndex out;
  out.encoding = Encoding::kZstd;
  const std::uint64_t begin = std::max(index.end(), data_begin);
  if (size <= begin) {
    if (size < data_begin) out.warning = "incomplete header (" + std::to_string(size) + " bytes)";
    return out;
  }
  out.scanned = size - begin;
  const auto frame_no = [&](std::size_t k) { return static_cast<std::int64_t>(index.frames() + k); };
  const std::size_t max_frame = ZSTD_compressBound(max_text_bytes(nucleotides)) + 4096;
  std::vector<char> buf(kChunk);
  std::uint64_t pos = begin;  // file offset of buf[0]
  std::size_t have = 0;
  std::int64_t last_step = index.frames() > 0 ? index.steps.back() : 0;
  std::vector<std::size_t> unknown_steps;
  std::vector<Found> found;
  std::uint64_t data_end = begin;  // end of the last zstd frame of a configuration (skippable frames apart)
  auto take = [&] {                // decodes the steps of what `found` holds and adds it to the index
    decode_steps(buf.data(), found, budget);
    for (const Found& f : found) {
      const std::size_t k = out.added.steps.size();
      if (!f.step_ok) unknown_steps.push_back(static_cast<std::size_t>(frame_no(k)));
      last_step = f.step_ok ? f.step : last_step;
      out.added.offsets.push_back(f.offset);
      out.added.lines.push_back(0);
      out.added.steps.push_back(last_step);
    }
    found.clear();
    if (progress)
      progress(std::min(1.0, static_cast<double>(data_end - begin) / static_cast<double>(size - begin)));
  };
  for (;;) {
    const auto want =
        static_cast<std::size_t>(std::min<std::uint64_t>(buf.size() - have, size - (pos + have)));
    if (want > 0 && !read_exact(fd, pos + have, buf.data() + have, want))
      throw std::system_error(errno ? errno : EIO, std::generic_category(), "reading the trajectory");
    have += want;
    const bool at_eof = pos + have == size;
    std::size_t off = 0;
    std::string stop;  // why the walk ends here, empty when it goes on
    bool refill = false;
    while (off < have) {
      const std::size_t r = ZSTD_findFrameCompressedSize(buf.data() + off, have - off);
      if (ZSTD_isError(r)) {
        const bool short_input = ZSTD_getErrorCode(r) == ZSTD_error_srcSize_wrong || have - off < 4;
        if (short_input && !at_eof) {
          refill = true;
          break;
        }
        const std::int64_t k = frame_no(out.added.steps.size() + found.size());
        stop = short_input
                   ? "incomplete last frame " + std::to_string(k) + " at byte " + std::to_string(pos + off) +
                         " (" + std::to_string(size - pos - off) + " bytes so far): not served until complete"
                   : "frame " + std::to_string(k) + " at byte " + std::to_string(pos + off) +
                         ": not a zstd frame (" + ZSTD_getErrorName(r) +
                         "; corrupt file?): frames from there on are not served";
        break;
      }
      if (!skippable(buf.data() + off)) {
        found.push_back({pos + off, off, r, 0, false});
        data_end = pos + off + r;
      }
      off += r;
    }
    if (index.frames() == 0 && out.added.steps.empty() && !found.empty()) {
      std::string text;
      const std::string why =
          decompress(buf.data() + found[0].at, found[0].size, max_text_bytes(nucleotides), text);
      if (why.empty() && second_header(text))
        throw ParseError(file, 0,
                         "its zstd frame holds more than one configuration (one configuration per zstd frame "
                         "is read, as oxDNA's trajectory_compression writes them; decompress the file with "
                         "`zstd -d` to read it as text)",
                         0);
    }
    take();
    if (!stop.empty()) {
      out.warning = stop;
      break;
    }
    if (!refill) break;  // everything up to the end of the file was walked
    if (off == 0) {      // one zstd frame larger than the buffer
      if (buf.size() >= max_frame) {
        out.warning = "frame " + std::to_string(frame_no(out.added.steps.size())) + " at byte " +
                      std::to_string(pos) + ": a zstd frame larger than " + std::to_string(max_frame) +
                      " bytes, too large for one configuration (corrupt file?): frames from there on are "
                      "not served";
        break;
      }
      buf.resize(std::min(buf.size() * 2, max_frame));
    } else {
      std::memmove(buf.data(), buf.data() + off, have - off);
      pos += off;
      have -= off;
    }
  }
  if (!out.added.steps.empty()) {
    out.added.offsets.push_back(data_end);
    out.added.lines.push_back(0);
  }
  if (!unknown_steps.empty()) {
    std::string list;
    for (std::size_t i = 0; i < unknown_steps.size() && i < 5; ++i)
      list += (i ? ", " : "") + std::to_string(unknown_steps[i]);
    if (unknown_steps.size() > 5) list += ", ...";
    const std::string w = std::to_string(unknown_steps.size()) + " frame(s) (" + list +
                          ") whose `t = STEP` line cannot be decompressed (corrupt?): shown with the step "
                          "before them; reading them fails";
    out.warning = out.warning.empty() ? w : w + "; " + out.warning;
  }
  return out;
}

void read_zstd_text(int fd, const std::string& file, std::uint64_t begin, std::uint64_t end,
                    std::size_t nucleotides, std::int64_t frame, std::string& text) {
  thread_local std::string compressed;
  compressed.resize(end - begin);
  if (!read_exact(fd, begin, compressed.data(), compressed.size()))
    throw ParseError(file, 0, "the file changed while reading it (shrank?): refresh the index", frame);
  const std::string why = decompress(compressed.data(), compressed.size(), max_text_bytes(nucleotides), text);
  if (!why.empty()) throw ParseError(file, 0, why, frame);
}

}  // namespace synopset::trajectory
