#pragma once
// PDB and mmCIF text of a Structure (issue 24). Pure: strings in, strings out.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "synopset/structure/structure.hpp"

namespace synopset::structure {

/// The two file formats.
enum class Format { pdb, cif };

/// "pdb" -> pdb; "cif" or "mmcif" -> cif; anything else: nullopt.
std::optional<Format> parse_format(std::string_view text);
/// "pdb" or "cif" (also the file extension).
const char* to_string(Format format);

/// Atom and TER serial numbers a PDB file can hold (five columns).
inline constexpr std::size_t kPdbMaxSerial = 99999;
/// Chains a PDB file can tell apart (one column: A-Z, a-z, 0-9).
inline constexpr std::size_t kPdbMaxChains = 62;

/// Throws FormatLimitError when `s` does not fit PDB's fixed columns: more than kPdbMaxSerial atoms
/// and TER records (one per chain), more than kPdbMaxChains chains, a residue number above 9999, or a
/// coordinate outside [-999.999, 9999.999] Angstrom. The message says to use cif.
void check_pdb_limits(const Structure& s);

/// The structure as a PDB file: REMARK 999 lines (provenance, the chains' strands), ATOM records
/// (occupancy 1.00, B-factor from the atom), a TER record after each chain, END. Lines of 80 columns.
/// Throws FormatLimitError (check_pdb_limits).
std::string write_pdb(const Structure& s);

/// The structure as an mmCIF file: one data block with `#` comment lines and `_synopset` items
/// (provenance), `_entity` and `_struct_asym` loops (one per chain, the strand in `details`) and the
/// `_atom_site` loop. Holds any number of atoms and chains.
std::string write_mmcif(const Structure& s);

/// write_pdb or write_mmcif.
std::string write_structure(const Structure& s, Format format);

}  // namespace synopset::structure
