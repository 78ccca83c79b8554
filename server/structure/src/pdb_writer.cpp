// PDB (format 3.3) fixed columns: ATOM and TER records, REMARK 999 free text, END.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "synopset/structure/writers.hpp"

namespace synopset::structure {
namespace {

constexpr std::size_t kRemarkWidth = 80 - 11;  // after "REMARK 999 "
constexpr double kPdbMinCoordinate = -999.999, kPdbMaxCoordinate = 9999.999;
constexpr std::int32_t kPdbMaxResidueSeq = 9999;

std::string too_big(const std::string& why) {
  return "PDB cannot hold this structure: " + why + "; use cif (mmCIF has no such limits)";
}

/// Appends `line` padded with spaces to 80 columns and a newline.
void put_line(std::string& out, const std::string& line) {
  out += line;
  if (line.size() < 80) out.append(80 - line.size(), ' ');
  out += '\n';
}

/// `text` as REMARK 999 lines, wrapped at spaces (a word longer than a line is cut).
void put_remark(std::string& out, const std::string& text) {
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t len = std::min(kRemarkWidth, text.size() - at);
    if (at + len < text.size()) {
      const std::size_t space = text.rfind(' ', at + len);
      if (space != std::string::npos && space > at) len = space - at;
    }
    put_line(out, "REMARK 999 " + text.substr(at, len));
    at += len;
    while (at < text.size() && text[at] == ' ') ++at;
  }
}

/// Columns 13-16: names shorter than four characters start in column 14 (one-letter elements).
std::string atom_name_field(const std::string& name) {
  std::string field = name.size() < 4 ? " " + name : name;
  field.resize(4, ' ');
  return field;
}

void put_remarks(std::string& out, const Structure& s) {
  const Provenance& p = s.provenance;
  put_remark(out, "SYNOPSET LEVEL-7 ATOMS OF AN OXDNA FRAME");
  put_remark(out, "DATASET: " + p.dataset);
  put_remark(out, "FRAME: " + std::to_string(p.frame) + "  STEP: " + std::to_string(p.step));
  put_remark(out, "MODEL: " + p.model);
  put_remark(out, "UNITS: " + p.units);
  put_remark(out, "B-FACTOR: " + p.bfactor);
  std::string chains = "CHAIN=STRAND:";
  for (const Chain& c : s.chains) chains += " " + c.id + "=" + std::to_string(c.strand);
  put_remark(out, chains);
}

bool fits_coordinate(double v) {
  const double rounded = std::round(v * 1000.0) / 1000.0;
  return rounded >= kPdbMinCoordinate && rounded <= kPdbMaxCoordinate;
}

}  // namespace

void check_pdb_limits(const Structure& s) {
  if (s.chains.size() > kPdbMaxChains)
    throw FormatLimitError(too_big(std::to_string(s.chains.size()) + " chains (strands) exceed its " +
                                   std::to_string(kPdbMaxChains) + " one-character chain ids"));
  if (s.atoms.size() + s.chains.size() > kPdbMaxSerial)
    throw FormatLimitError(too_big(std::to_string(s.atoms.size()) + " atoms and " +
                                   std::to_string(s.chains.size()) + " TER records exceed its " +
                                   std::to_string(kPdbMaxSerial) + " serial numbers"));
  for (const Residue& r : s.residues)
    if (r.seq > kPdbMaxResidueSeq)
      throw FormatLimitError(too_big("residue number " + std::to_string(r.seq) + " exceeds its 4 columns"));
  for (const Atom& a : s.atoms)
    for (int k = 0; k < 3; ++k)
      if (!fits_coordinate(a.position_A[k]))
        throw FormatLimitError(too_big("coordinate " + std::to_string(a.position_A[k]) +
                                       " A is outside its 8 columns [-999.999, 9999.999]"));
}

std::string write_pdb(const Structure& s) {
  check_pdb_limits(s);
  std::string out;
  out.reserve(81 * (s.atoms.size() + s.chains.size() + 16));
  put_remarks(out, s);
  std::size_t serial = 0;
  char line[96];
  for (std::size_t a = 0; a < s.atoms.size(); ++a) {
    const Atom& atom = s.atoms[a];
    const Residue& res = s.residues[atom.residue];
    const Chain& chain = s.chains[res.chain];
    std::snprintf(line, sizeof line, "ATOM  %5zu %s %3s %c%4d    %8.3f%8.3f%8.3f%6.2f%6.2f          %2c",
                  ++serial, atom_name_field(atom.name).c_str(), res.name.c_str(), chain.id[0], res.seq,
                  atom.position_A.x, atom.position_A.y, atom.position_A.z, 1.0, atom.bfactor, atom.element);
    put_line(out, line);
    const bool chain_ends = a + 1 == s.atoms.size() || s.residues[s.atoms[a + 1].residue].chain != res.chain;
    if (chain_ends) {
      std::snprintf(line, sizeof line, "TER   %5zu      %3s %c%4d", ++serial, res.name.c_str(), chain.id[0],
                    res.seq);
      put_line(out, line);
    }
  }
  put_line(out, "END");
  return out;
}

}  // namespace synopset::structure
