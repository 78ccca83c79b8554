#pragma once
// Test helper: a video file decoded back with libavformat/libavcodec (what a player sees).
#include <filesystem>
#include <string>
#include <vector>

#include "synopset/renderer/image.hpp"

namespace synopset::testing {

struct DecodedVideo {
  std::string codec;   ///< libavcodec's name: "h264", "vp9"
  std::string format;  ///< the demuxer's names, e.g. "mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm"
  int width = 0, height = 0;
  double fps = 0.0;                     ///< the stream's average frame rate
  double duration_s = 0.0;              ///< the container's duration
  std::vector<renderer::Image> frames;  ///< decoded, bottom-up RGBA (as the renderer writes images)
};

/// Decodes every frame of `file`; throws std::runtime_error when it cannot.
DecodedVideo decode_video(const std::filesystem::path& file);

/// Peak signal-to-noise ratio of the RGB channels of two images of one size, in dB (inf: identical).
double psnr(const renderer::Image& a, const renderer::Image& b);
/// The same of their luma (BT.601 Y), video coding's usual measure: 4:2:0 video keeps colour at half
/// resolution, so thin coloured lines lose chroma whatever the quality.
double psnr_luma(const renderer::Image& a, const renderer::Image& b);

}  // namespace synopset::testing
