#pragma once
// zstd-compressed trajectories: oxDNA's `trajectory_compression = true` format (an 8-byte header `O X D
// 0x01`, header version 1, compression level, 2 reserved bytes, then one zstd frame per configuration)
// and bare zstd frames (the zstd magic at byte 0), one configuration per zstd frame. The index holds
// compressed byte offsets (the start of each configuration's zstd frame) and no line numbers (0).
#include <cstdint>
#include <functional>
#include <string>

#include "index_extend.hpp"
#include "synopset/trajectory/frame.hpp"

namespace synopset::trajectory {

/// How a file is stored, told by its first bytes.
struct FileEncoding {
  Encoding encoding = Encoding::kText;
  std::uint64_t data_begin = 0;  ///< where the first configuration (text) or zstd frame starts
};

/// Reads the first bytes of the open file. Throws ParseError for an oxDNA header of another version.
FileEncoding detect_encoding(int fd, std::uint64_t size, const std::string& file);

/// Indexes the zstd frames of [max(index.end(), data_begin), size): walks frame boundaries with
/// ZSTD_findFrameCompressedSize over large preads and decompresses each new frame only up to its `t =
/// STEP` line (on `budget`). A zstd frame cut by the end of the file is an incomplete last frame
/// (`warning`); bytes that are not a zstd frame end the index there (`warning`: frames from there on are
/// not served). A frame whose first line cannot be decoded keeps its place with the previous frame's step
/// (named in `warning`); reading it throws. Throws ParseError when frame 0 holds more than one
/// configuration.
TailIndex index_zstd_tail(int fd, const std::string& file, const FrameIndex& index, std::uint64_t data_begin,
                          std::uint64_t size, std::size_t nucleotides, parallel::ThreadBudget& budget,
                          const std::function<void(double)>& progress);

/// Reads the compressed bytes [begin, end) of configuration `frame` and decompresses them into `text` (the
/// configuration as oxDNA wrote it). Throws ParseError "file: frame K: ...".
void read_zstd_text(int fd, const std::string& file, std::uint64_t begin, std::uint64_t end,
                    std::size_t nucleotides, std::int64_t frame, std::string& text);

}  // namespace synopset::trajectory
