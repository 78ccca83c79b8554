#include "synopset/renderer/layout.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <glm/glm.hpp>

namespace synopset::renderer {
namespace {

std::string location(const std::string& file, std::size_t line) {
  return file + ":" + std::to_string(line);
}

// SPEC §2's rule, as every reader applies it (server/trajectory's text_lines.hpp, which the renderer may
// not include): blanks are spaces and tabs; lines end at LF, CRLF or a lone CR.
bool is_blank(char ch) {
  return ch == ' ' || ch == '\t';
}

/// Splits a line into blank/tab separated tokens.
std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !is_blank(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

template <class T>
bool parse_number(std::string_view tok, T& value) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

LayoutFile::Entry parse_line(const std::vector<std::string_view>& toks, const std::string& file,
                             std::size_t line) {
  LayoutFile::Entry e;
  e.line = line;
  if (!parse_number(toks[0], e.strand_id) || e.strand_id < 1)
    throw LayoutError(file, line, "strand id must be a positive integer, got '" + std::string(toks[0]) + "'");
  if ((toks.size() - 1) % 4 != 0 || toks.size() < 5)
    throw LayoutError(file, line,
                      "expected the strand id followed by groups of 4 numbers 'k x y z', got " +
                          std::to_string(toks.size() - 1) + " numbers after the id");
  for (std::size_t i = 1; i < toks.size(); i += 4) {
    LayoutPoint p;
    if (!parse_number(toks[i], p.k) || p.k < 0)
      throw LayoutError(
          file, line, "nucleotide index must be a non-negative integer, got '" + std::string(toks[i]) + "'");
    for (int d = 0; d < 3; ++d) {
      float v = 0.0f;
      if (!parse_number(toks[i + 1 + d], v) || !std::isfinite(v))
        throw LayoutError(file, line,
                          "coordinate must be a finite number, got '" + std::string(toks[i + 1 + d]) + "'");
      p.p[d] = v;
    }
    e.points.push_back(p);
  }
  return e;
}

}  // namespace

LayoutError::LayoutError(const std::string& file, std::size_t line, const std::string& message)
    : std::runtime_error(location(file, line) + ": " + message), line_(line) {}

bool Layout::empty() const {
  return std::all_of(strands.begin(), strands.end(), [](const StrandLayout& s) { return s.points.empty(); });
}

LayoutFile parse_layout(std::string_view text, const std::string& file) {
  LayoutFile out;
  out.file = file;
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = text.size();
    ++line_no;
    auto toks = tokens_of(text.substr(pos, end - pos));
    pos = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
    if (toks.empty()) continue;
    out.entries.push_back(parse_line(toks, file, line_no));
  }
  if (out.entries.empty()) throw LayoutError(file, line_no, "layout file has no strand lines");
  return out;
}

LayoutFile read_layout(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LayoutError(path.string(), 0, "cannot open layout file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_layout(ss.str(), path.string());
}

Layout resolve_layout(const LayoutFile& file, const std::vector<StrandShape>& strands) {
  Layout out;
  out.strands.resize(strands.size());
  std::vector<std::size_t> seen_line(strands.size(), 0);
  for (const auto& e : file.entries) {
    auto it = std::find_if(strands.begin(), strands.end(),
                           [&](const StrandShape& s) { return s.id == e.strand_id; });
    if (it == strands.end())
      throw LayoutError(file.file, e.line,
                        "strand " + std::to_string(e.strand_id) + " is not in the topology");
    const std::size_t s = std::size_t(it - strands.begin());
    if (seen_line[s] != 0)
      throw LayoutError(
          file.file, e.line,
          "strand " + std::to_string(e.strand_id) + " already given on line " + std::to_string(seen_line[s]));
    seen_line[s] = e.line;
    auto& pts = out.strands[s].points;
    for (const auto& p : e.points) {
      if (p.k >= it->length)
        throw LayoutError(file.file, e.line,
                          "nucleotide " + std::to_string(p.k) + " is beyond strand " +
                              std::to_string(e.strand_id) + " (" + std::to_string(it->length) +
                              " nucleotides)");
      pts.push_back({it->file_order_3to5 ? it->length - 1 - p.k : p.k, p.p});
    }
    std::stable_sort(pts.begin(), pts.end(),
                     [](const LayoutPoint& a, const LayoutPoint& b) { return a.k < b.k; });
  }
  return out;
}

Fit2d fit_layout2d(const Layout& layout, int width, int height, float margin) {
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const auto& s : layout.strands)
    for (const auto& p : s.points) {
      lo = glm::min(lo, glm::vec2(p.p));
      hi = glm::max(hi, glm::vec2(p.p));
    }
  Fit2d fit;
  if (lo.x > hi.x) {  // no points: identity-ish mapping around the centre
    fit.scale = 0.5f * float(std::min(width, height));
    fit.offset = glm::vec2(width, height) * 0.5f;
    return fit;
  }
  const float m = margin * float(std::min(width, height));
  const glm::vec2 avail = glm::max(glm::vec2(width, height) - 2.0f * m, glm::vec2(1.0f));
  const glm::vec2 extent = glm::max(hi - lo, glm::vec2(1e-6f));
  fit.scale = std::min(avail.x / extent.x, avail.y / extent.y);
  fit.offset = glm::vec2(width, height) * 0.5f - fit.scale * (lo + hi) * 0.5f;
  return fit;
}

Layout layout3d_to_world(const Layout& normalised, float structure_radius) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const auto& s : normalised.strands)
    for (const auto& p : s.points) {
      lo = glm::min(lo, p.p);
      hi = glm::max(hi, p.p);
    }
  Layout out = normalised;
  if (lo.x > hi.x) return out;
  const glm::vec3 centre = (lo + hi) * 0.5f;
  float r = 0.0f;
  for (const auto& s : normalised.strands)
    for (const auto& p : s.points) r = std::max(r, glm::length(p.p - centre));
  const float scale = r > 0.0f ? structure_radius / r : 1.0f;
  for (auto& s : out.strands)
    for (auto& p : s.points) p.p = (p.p - centre) * scale;
  return out;
}

float bounding_radius(const std::vector<glm::vec3>& positions) {
  if (positions.empty()) return 0.0f;
  glm::dvec3 sum(0.0);
  for (const auto& p : positions) sum += glm::dvec3(p);
  const glm::vec3 c(sum / double(positions.size()));
  float r = 0.0f;
  for (const auto& p : positions) r = std::max(r, glm::length(p - c));
  return r;
}

}  // namespace synopset::renderer
