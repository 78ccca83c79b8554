// Pure tests of the image codecs.
#include <catch2/catch.hpp>

#include "synopset/renderer/image.hpp"

using namespace synopset::renderer;

namespace {
Image gradient(int w, int h) {
  Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto* p = img.rgba.data() + 4 * (std::size_t(y) * w + x);
      p[0] = std::uint8_t(x * 255 / (w - 1));
      p[1] = std::uint8_t(y * 255 / (h - 1));
      p[2] = 40;
      p[3] = 255;
    }
  return img;
}
}  // namespace

TEST_CASE("PNG round trip keeps every pixel, bottom-up rows") {
  const Image img = gradient(37, 21);
  const Image back = decode_png(encode_png(img));
  CHECK(back.width == 37);
  CHECK(back.height == 21);
  CHECK(back.rgba == img.rgba);
}

TEST_CASE("JPEG encoding gives a JPEG stream and reuses its buffer") {
  JpegEncoder enc;
  std::vector<std::uint8_t> out;
  enc.encode_into(gradient(64, 48), 80, out);
  REQUIRE(out.size() > 100);
  CHECK(out[0] == 0xFF);
  CHECK(out[1] == 0xD8);
  CHECK(out[out.size() - 2] == 0xFF);
  CHECK(out[out.size() - 1] == 0xD9);
  const std::size_t first = out.size();
  enc.encode_into(gradient(64, 48), 80, out);
  CHECK(out.size() == first);
  CHECK_THROWS(enc.encode_into(Image{}, 80, out));
}
