#include "synopset/renderer/atom_templates.hpp"

#include <algorithm>
#include <charconv>

#include <glm/geometric.hpp>

namespace synopset::renderer {

namespace data {
extern const char* const atom_templates_tsv;
}

namespace {

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start <= line.size()) {
    const std::size_t tab = line.find('\t', start);
    const std::size_t end = tab == std::string_view::npos ? line.size() : tab;
    out.push_back(line.substr(start, end - start));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return out;
}

float to_float(std::string_view s, const std::string& where) {
  float v = 0.0f;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) {
    throw AtomTemplateError(where + ": not a number: '" + std::string(s) + "'");
  }
  return v;
}

int base_index(std::string_view b) {
  if (b == "A") return 0;
  if (b == "G") return 1;
  if (b == "C") return 2;
  if (b == "T") return 3;
  return -1;
}

}  // namespace

const std::vector<TemplateAtom>& AtomTemplates::of(Base b) const {
  const auto i = static_cast<std::size_t>(b);
  return i < 4 ? by_base[i] : by_base[0];
}

std::size_t AtomTemplates::max_atoms() const {
  std::size_t m = 0;
  for (const auto& t : by_base) m = std::max(m, t.size());
  return m;
}

AtomTemplates parse_atom_templates(std::string_view text, const std::string& file) {
  AtomTemplates out;
  std::size_t line_no = 0;
  bool header_seen = false;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = file + ":" + std::to_string(line_no);
    const auto f = split_tabs(line);
    if (!header_seen) {
      if (f.size() < 7 || f[0] != "base") throw AtomTemplateError(where + ": expected the header line");
      header_seen = true;
      continue;
    }
    if (f.size() != 7) throw AtomTemplateError(where + ": expected 7 tab-separated fields");
    const int b = base_index(f[0]);
    if (b < 0) throw AtomTemplateError(where + ": unknown base '" + std::string(f[0]) + "'");
    if (f[2].size() != 1) throw AtomTemplateError(where + ": element must be one letter");
    TemplateAtom atom;
    atom.name = std::string(f[1]);
    atom.element = f[2][0];
    atom.local =
        glm::vec3(to_float(f[3], where), to_float(f[4], where), to_float(f[5], where)) / kAngstromPerUnit;
    atom.radius = to_float(f[6], where) / kAngstromPerUnit;
    if (!(atom.radius > 0.0f)) throw AtomTemplateError(where + ": radius must be positive");
    out.by_base[static_cast<std::size_t>(b)].push_back(std::move(atom));
  }
  for (std::size_t b = 0; b < 4; ++b) {
    if (out.by_base[b].empty())
      throw AtomTemplateError(file + ": no atoms for base " + std::string(1, "AGCT"[b]));
  }
  return out;
}

NucleotideAxes nucleotide_axes(glm::vec3 a1, glm::vec3 a3) {
  NucleotideAxes axes;
  axes.a3 = glm::normalize(a3);
  const glm::vec3 ortho = a1 - glm::dot(a1, axes.a3) * axes.a3;
  axes.a1 = glm::length(ortho) > 1e-8f ? glm::normalize(ortho) : glm::vec3(1, 0, 0);
  axes.a2 = glm::cross(axes.a3, axes.a1);
  return axes;
}

const AtomTemplates& atom_templates() {
  static const AtomTemplates table = parse_atom_templates(data::atom_templates_tsv, "atom_templates.tsv");
  return table;
}

}  // namespace synopset::renderer
