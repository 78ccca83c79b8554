// Captions (issue 23): FreeType text drawn where a viewer reads it, and UTF-8 decoded as written.
#include <catch2/catch.hpp>

#include "caption_painter.hpp"

using namespace synopset;
using namespace synopset::video;

namespace {

renderer::Image grey(int w, int h) {
  renderer::Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(std::size_t(4) * w * h, 128);
  return img;
}

/// Pixels of rows [y0, y1) (top-down) that differ from the grey background / that are near white.
struct Counts {
  long changed = 0, white = 0;
};
Counts count_rows(const renderer::Image& img, int y0, int y1) {
  Counts c;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, img.height - 1 - y);
      c.changed += p[0] != 128;
      c.white += p[0] > 230 && p[1] > 230 && p[2] > 230;
    }
  return c;
}

}  // namespace

TEST_CASE("a caption is white text on a dark band near the bottom and the rest of the frame is untouched",
          "[video]") {
  CaptionPainter painter(find_caption_font());  // scripts/setup.sh installs fonts-dejavu-core
  renderer::Image img = grey(320, 180);
  painter.draw("Melting at 85 °C", img);
  const Counts top = count_rows(img, 0, 90);
  const Counts bottom = count_rows(img, 90, 180);
  CHECK(top.changed == 0);
  CHECK(bottom.changed > 320 * 10);  // the band
  CHECK(bottom.white > 40);          // the letters
  // A long caption wraps onto more lines: a taller band, nothing drawn outside the image.
  renderer::Image two = grey(320, 180);
  painter.draw("a caption long enough that it cannot fit on one line of a small video frame", two);
  CHECK(count_rows(two, 0, 180).changed > bottom.changed);
  renderer::Image none = grey(320, 180);
  painter.draw("", none);
  CHECK(count_rows(none, 0, 180).changed == 0);
}

TEST_CASE("UTF-8 captions decode to their code points and malformed bytes to U+FFFD", "[video]") {
  CHECK(decode_utf8("ab") == U"ab");
  CHECK(decode_utf8("85 \xC2\xB0"
                    "C") == U"85 \u00B0C");
  CHECK(decode_utf8("\xE2\x9C\x93") == U"\u2713");
  CHECK(decode_utf8("\xF0\x9F\x98\x80") == U"\U0001F600");
  CHECK(decode_utf8("\xFF"
                    "a") == U"\uFFFDa");
  CHECK(decode_utf8("\xE2\x9C") == U"\uFFFD\uFFFD");  // cut short
}

TEST_CASE("a missing font is reported with what to install", "[video]") {
  ::setenv("SYNOPSET_FONT", "/nonexistent/font.ttf", 1);
  CHECK_THROWS_WITH(find_caption_font(), Catch::Contains("no such font file"));
  ::unsetenv("SYNOPSET_FONT");
  CHECK_THROWS_WITH(CaptionPainter("/nonexistent/font.ttf"), Catch::Contains("not a font FreeType can read"));
}
