#include "caption_painter.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace synopset::video {
namespace {

constexpr const char* kFontCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
};
constexpr double kTextHeightFraction = 0.045;  ///< pixel size of the font per image height
constexpr int kMinPixelSize = 10;
constexpr float kBandAlpha = 0.55f;

/// A laid-out line: its code points and its width in pixels.
struct Line {
  std::u32string text;
  int width = 0;
};

/// Continuation bytes after a UTF-8 lead byte, or -1 for a byte that cannot start a sequence.
int continuation_bytes(unsigned char c) {
  if (c < 0x80) return 0;
  if ((c & 0xE0) == 0xC0) return 1;
  if ((c & 0xF0) == 0xE0) return 2;
  if ((c & 0xF8) == 0xF0) return 3;
  return -1;
}

}  // namespace

std::u32string decode_utf8(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int n = continuation_bytes(c);
    bool ok = n >= 0 && i + static_cast<std::size_t>(n) < text.size();
    char32_t cp = n <= 0 ? c : c & (0x3F >> n);
    for (int k = 1; ok && k <= n; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      ok = (b & 0xC0) == 0x80;
      cp = (cp << 6) | (b & 0x3F);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? n + 1 : 1;
  }
  return out;
}

std::filesystem::path find_caption_font() {
  if (const char* env = std::getenv("SYNOPSET_FONT"); env && *env) {
    if (!std::filesystem::is_regular_file(env))
      throw std::runtime_error(std::string("SYNOPSET_FONT=") + env + ": no such font file");
    return env;
  }
  for (const char* p : kFontCandidates)
    if (std::filesystem::is_regular_file(p)) return p;
  throw std::runtime_error(
      "captions need a TrueType font: install Debian's fonts-dejavu-core (DejaVuSans.ttf) or set "
      "SYNOPSET_FONT to a .ttf file");
}

struct CaptionPainter::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::filesystem::path file;
  int pixel_size = 0;

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  void set_size(int image_height) {
    const int px = std::max(kMinPixelSize, static_cast<int>(image_height * kTextHeightFraction));
    if (px == pixel_size) return;
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px)) != 0)
      throw std::runtime_error(file.string() + ": cannot set the font size");
    pixel_size = px;
  }

  int advance(char32_t c) {
    if (FT_Load_Char(face, c, FT_LOAD_DEFAULT) != 0) return 0;
    return static_cast<int>(face->glyph->advance.x >> 6);
  }

  /// Greedy word wrap of `text` into lines at most `max_width` pixels wide (a longer word stays whole).
  std::vector<Line> wrap(const std::u32string& text, int max_width) {
    std::vector<Line> lines(1);
    Line word;
    const int space = advance(U' ');
    const auto flush_word = [&] {
      if (word.text.empty()) return;
      Line& last = lines.back();
      if (!last.text.empty() && last.width + space + word.width > max_width) lines.push_back({});
      Line& target = lines.back();
      if (!target.text.empty()) target.text += U' ', target.width += space;
      target.text += word.text;
      target.width += word.width;
      word = {};
    };
    for (char32_t c : text) {
      if (c == U'\n') {
        flush_word();
        lines.push_back({});
      } else if (c == U' ' || c == U'\t') {
        flush_word();
      } else {
        word.text += c;
        word.width += advance(c);
      }
    }
    flush_word();
    return lines;
  }

  /// Blends one glyph bitmap in white at (x, top) in top-down image coordinates.
  static void blend_glyph(const FT_Bitmap& bm, int x, int top, renderer::Image& image) {
    for (unsigned r = 0; r < bm.rows; ++r) {
      const int y = top + static_cast<int>(r);
      if (y < 0 || y >= image.height) continue;
      std::uint8_t* row =
          image.rgba.data() + 4 * static_cast<std::size_t>(image.height - 1 - y) * image.width;
      for (unsigned c = 0; c < bm.width; ++c) {
        const int px = x + static_cast<int>(c);
        if (px < 0 || px >= image.width) continue;
        const float a = bm.buffer[r * bm.pitch + c] / 255.0f;
        for (int k = 0; k < 3; ++k)
          row[4 * px + k] = static_cast<std::uint8_t>(row[4 * px + k] * (1 - a) + 255 * a + 0.5f);
      }
    }
  }

  /// Darkens rows [top, bottom) of the image (top-down) across its width.
  static void darken_band(int top, int bottom, renderer::Image& image) {
    for (int y = std::max(0, top); y < std::min(bottom, image.height); ++y) {
      std::uint8_t* row =
          image.rgba.data() + 4 * static_cast<std::size_t>(image.height - 1 - y) * image.width;
      for (int x = 0; x < image.width; ++x)
        for (int k = 0; k < 3; ++k)
          row[4 * x + k] = static_cast<std::uint8_t>(row[4 * x + k] * (1 - kBandAlpha));
    }
  }

  void draw_line(const Line& line, int baseline, renderer::Image& image) {
    int x = (image.width - line.width) / 2;
    for (char32_t c : line.text) {
      if (FT_Load_Char(face, c, FT_LOAD_RENDER) != 0) continue;
      const FT_GlyphSlot g = face->glyph;
      blend_glyph(g->bitmap, x + g->bitmap_left, baseline - g->bitmap_top, image);
      x += static_cast<int>(g->advance.x >> 6);
    }
  }
};

CaptionPainter::CaptionPainter(const std::filesystem::path& font_file) : impl_(std::make_unique<Impl>()) {
  impl_->file = font_file;
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("cannot start FreeType");
  if (FT_New_Face(impl_->library, font_file.c_str(), 0, &impl_->face) != 0)
    throw std::runtime_error(font_file.string() + ": not a font FreeType can read");
}

CaptionPainter::~CaptionPainter() = default;

void CaptionPainter::draw(const std::string& text, renderer::Image& image) {
  if (text.empty() || image.width <= 0 || image.height <= 0) return;
  Impl& m = *impl_;
  m.set_size(image.height);
  const std::vector<Line> lines = m.wrap(decode_utf8(text), image.width * 9 / 10);
  const int line_height = static_cast<int>(m.face->size->metrics.height >> 6);
  const int ascender = static_cast<int>(m.face->size->metrics.ascender >> 6);
  const int pad = line_height / 3;
  const int bottom = image.height - line_height;  // one line's height above the bottom edge
  const int top = bottom - static_cast<int>(lines.size()) * line_height - 2 * pad;
  Impl::darken_band(top, bottom, image);
  for (std::size_t i = 0; i < lines.size(); ++i)
    m.draw_line(lines[i], top + pad + ascender + static_cast<int>(i) * line_height, image);
}

}  // namespace synopset::video
