#pragma once
// The one place that talks to FFmpeg's libraries (issue 23): RGBA images in, an MP4 or WebM file out.
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "synopset/renderer/image.hpp"

namespace synopset::video {

/// The encoder or the muxer failed; what() names the output file and FFmpeg's error text.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// H.264 (libx264) in MP4, or VP9 (libvpx-vp9) in WebM.
enum class Codec { h264, vp9 };

/// The codec for an output file's extension (.mp4: H.264, .webm: VP9, case-insensitive). Throws
/// VideoError for any other.
Codec codec_for_path(const std::filesystem::path& file);

/// Encodes frames of one size at a constant frame rate into `file` (4:2:0, limited range, BT.601, at a
/// constant rate factor). Not thread-safe. A file not finish()ed is closed unfinished by the destructor.
class VideoEncoder {
 public:
  /// Opens `file` (its extension picks the codec) and writes the container header. Throws VideoError.
  VideoEncoder(const std::filesystem::path& file, int width, int height, double fps, int crf);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Appends one frame: `image` is bottom-up RGBA of the encoder's size (as the renderer gives it).
  /// Throws VideoError.
  void write(const renderer::Image& image);
  /// Flushes the encoder and writes the trailer; the file is complete. Throws VideoError.
  void finish();
  /// Frames written so far.
  std::int64_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace synopset::video
