#pragma once
// Captions drawn into video frames with FreeType (issue 23).
#include <filesystem>
#include <memory>
#include <string>

#include "synopset/renderer/image.hpp"

namespace synopset::video {

/// The caption font: $SYNOPSET_FONT when set, else Debian's DejaVu Sans (fonts-dejavu-core), looked up
/// at run time. Throws std::runtime_error saying what to install when none exists.
std::filesystem::path find_caption_font();

/// Draws captions: white UTF-8 text, word-wrapped to 90 % of the width, centred near the bottom on a
/// translucent dark band, its size a fraction of the image height. Not thread-safe.
class CaptionPainter {
 public:
  /// Loads `font_file`. Throws std::runtime_error naming the file.
  explicit CaptionPainter(const std::filesystem::path& font_file);
  ~CaptionPainter();
  CaptionPainter(const CaptionPainter&) = delete;
  CaptionPainter& operator=(const CaptionPainter&) = delete;

  /// Draws `text` into `image` (bottom-up RGBA, as the renderer gives it); empty text draws nothing.
  void draw(const std::string& text, renderer::Image& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The code points of UTF-8 `text`; a malformed byte becomes U+FFFD.
std::u32string decode_utf8(const std::string& text);

}  // namespace synopset::video
