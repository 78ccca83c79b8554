#pragma once
// The atom templates of level 7 (SPEC §4): pure data and placement, no GL. Level 7 draws these atoms;
// the structure exports (server/structure: PDB, mmCIF) write the same ones.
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

/// A nucleotide's orthonormal frame as level 7 places its atoms: a3 normalised, a1 made orthogonal to
/// it (x when degenerate), a2 = a3 x a1.
struct NucleotideAxes {
  glm::vec3 a1{1.0f, 0.0f, 0.0f};
  glm::vec3 a2{0.0f, 1.0f, 0.0f};
  glm::vec3 a3{0.0f, 0.0f, 1.0f};
};

/// The frame level 7 uses for a nucleotide with orientation vectors a1, a3 (any length, a3 non-zero).
NucleotideAxes nucleotide_axes(glm::vec3 a1, glm::vec3 a3);

}  // namespace synopset::renderer
