#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// Angstrom per oxDNA length unit.
inline constexpr float kAngstromPerUnit = 8.518f;

/// One heavy atom of a nucleotide template, in the nucleotide's oxDNA frame: position = r + x a1 +
/// y a2 + z a3 with a2 = a3 x a1, all in oxDNA units.
struct TemplateAtom {
  std::string name;  ///< PDB atom name, e.g. "C1'"
  char element = 'C';
  glm::vec3 local{0.0f};
  float radius = 0.2f;  ///< Bondi van der Waals radius, oxDNA units
};

/// The per-base templates (index = Base: A, G, C, T), from renderer/data/atom_templates.tsv (made by
/// tools/atom_templates.py from an Open Babel ideal B-DNA duplex; see the file's header).
struct AtomTemplates {
  std::array<std::vector<TemplateAtom>, 4> by_base;
  /// Template for a base; `other` (custom types) uses A's.
  const std::vector<TemplateAtom>& of(Base b) const;
  std::size_t max_atoms() const;
};

/// A template table is malformed; what() reads "file:line: message".
class AtomTemplateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses the tab-separated table (# comments, a header line, then base atom element x y z radius in
/// Angstrom). Throws AtomTemplateError.
AtomTemplates parse_atom_templates(std::string_view text, const std::string& file);
/// The table embedded in the renderer at build time, parsed once (thread-safe).
const AtomTemplates& atom_templates();

/// World position of a template atom for a nucleotide at r with unit a1, a3.
inline glm::vec3 place_atom(const TemplateAtom& atom, glm::vec3 r, glm::vec3 a1, glm::vec3 a2, glm::vec3 a3) {
  return r + atom.local.x * a1 + atom.local.y * a2 + atom.local.z * a3;
}

}  // namespace synopset::renderer
