#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <png.h>
#include <turbojpeg.h>

#include "synopset/renderer/image.hpp"

namespace synopset::renderer {

JpegEncoder::JpegEncoder() : handle_(tjInitCompress()) {
  if (handle_ == nullptr) throw std::runtime_error(std::string("tjInitCompress failed: ") + tjGetErrorStr());
}

JpegEncoder::~JpegEncoder() {
  if (buffer_ != nullptr) tjFree(buffer_);
  if (handle_ != nullptr) tjDestroy(static_cast<tjhandle>(handle_));
}

void JpegEncoder::encode_into(const Image& image, int quality, std::vector<std::uint8_t>& out) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() < std::size_t(image.width) * image.height * 4)
    throw std::runtime_error("encode_jpeg: empty or short image");
  const unsigned long need = tjBufSize(image.width, image.height, TJSAMP_420);
  if (need > capacity_) {
    if (buffer_ != nullptr) tjFree(buffer_);
    buffer_ = tjAlloc(int(need));
    if (buffer_ == nullptr) throw std::runtime_error("tjAlloc failed");
    capacity_ = need;
  }
  unsigned long size = capacity_;
  if (tjCompress2(static_cast<tjhandle>(handle_), image.rgba.data(), image.width, 0, image.height, TJPF_RGBX,
                  &buffer_, &size, TJSAMP_420, std::clamp(quality, 1, 100),
                  TJFLAG_BOTTOMUP | TJFLAG_NOREALLOC) != 0)
    throw std::runtime_error(std::string("tjCompress2 failed: ") +
                             tjGetErrorStr2(static_cast<tjhandle>(handle_)));
  out.assign(buffer_, buffer_ + size);
}

std::vector<std::uint8_t> JpegEncoder::encode(const Image& image, int quality) {
  std::vector<std::uint8_t> out;
  encode_into(image, quality, out);
  return out;
}

namespace {

void png_write_to_vector(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

struct PngReader {
  const std::vector<std::uint8_t>* bytes;
  std::size_t pos = 0;
};

void png_read_from_vector(png_structp png, png_bytep data, png_size_t n) {
  auto* r = static_cast<PngReader*>(png_get_io_ptr(png));
  if (r->pos + n > r->bytes->size()) png_error(png, "truncated PNG");
  std::memcpy(data, r->bytes->data() + r->pos, n);
  r->pos += n;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::runtime_error("encode_png: empty image");
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) throw std::runtime_error("png_create_write_struct failed");
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed to encode");
  }
  png_set_write_fn(png, &out, png_write_to_vector, nullptr);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  for (int y = image.height - 1; y >= 0; --y)  // PNG rows run top-down
    png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

Image decode_png(const std::vector<std::uint8_t>& bytes) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) throw std::runtime_error("png_create_read_struct failed");
  Image img;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error("libpng failed to decode");
  }
  PngReader reader{&bytes};
  png_set_read_fn(png, &reader, png_read_from_vector);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img.width = int(png_get_image_width(png, info));
  img.height = int(png_get_image_height(png, info));
  img.rgba.resize(std::size_t(img.width) * img.height * 4);
  for (int y = img.height - 1; y >= 0; --y)
    png_read_row(png, img.rgba.data() + std::size_t(y) * img.width * 4, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

void write_image(const std::filesystem::path& path, const Image& image, int jpeg_quality) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  std::vector<std::uint8_t> bytes;
  if (ext == ".png") {
    bytes = encode_png(image);
  } else if (ext == ".jpg" || ext == ".jpeg") {
    JpegEncoder enc;
    bytes = enc.encode(image, jpeg_quality);
  } else {
    throw std::runtime_error(path.string() + ": output must end in .png, .jpg or .jpeg");
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path.string() + ": cannot open for writing");
  f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!f) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace synopset::renderer
