#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace synopset::renderer {

/// An RGBA8 image with rows bottom-up (GL read-back order): pixel (x, y) with y = 0 the bottom row is
/// at rgba[4 * (y * width + x)].
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  const std::uint8_t* pixel(int x, int y) const { return rgba.data() + 4 * (std::size_t(y) * width + x); }
};

/// TurboJPEG compressor with a reusable handle and output buffer (4:2:0, TJPF_RGBX,
/// TJFLAG_BOTTOMUP). Not thread-safe; one per thread.
class JpegEncoder {
 public:
  JpegEncoder();
  ~JpegEncoder();
  JpegEncoder(const JpegEncoder&) = delete;
  JpegEncoder& operator=(const JpegEncoder&) = delete;
  /// Compresses `image` at `quality` (1..100) into `out` (resized). Throws std::runtime_error.
  void encode_into(const Image& image, int quality, std::vector<std::uint8_t>& out);
  std::vector<std::uint8_t> encode(const Image& image, int quality);

 private:
  void* handle_ = nullptr;
  unsigned char* buffer_ = nullptr;
  unsigned long capacity_ = 0;
};

/// PNG (RGBA, top-down as the file format requires) in memory. Throws std::runtime_error.
std::vector<std::uint8_t> encode_png(const Image& image);
/// Decodes a PNG written by encode_png (or any 8-bit RGB/RGBA PNG) into a bottom-up Image.
Image decode_png(const std::vector<std::uint8_t>& bytes);

/// Writes `image` as PNG or JPEG chosen by the extension (.png, .jpg/.jpeg). Throws
/// std::runtime_error with the path on failure.
void write_image(const std::filesystem::path& path, const Image& image, int jpeg_quality = 90);

}  // namespace synopset::renderer
