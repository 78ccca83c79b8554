#pragma once
// An atomistic structure as PDB and mmCIF files hold it: chains (one per strand), residues (one per
// nucleotide) and atoms, in Angstrom. Plain data: the writers need nothing else.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace synopset::structure {

/// One chain: the atoms of one strand.
struct Chain {
  std::string id;  ///< chain_id(index of the chain)
  int strand = 0;  ///< 1-based strand id, as in the topology
};

/// One residue: the atoms of one nucleotide.
struct Residue {
  std::string name;             ///< "DA", "DC", "DG" or "DT" (the template drawn)
  std::uint32_t chain = 0;      ///< index into Structure::chains
  std::int32_t seq = 1;         ///< 1-based position in the strand, 5' -> 3'
  std::int32_t nucleotide = 0;  ///< global nucleotide index (0-based, topology order)
};

/// One atom.
struct Atom {
  std::string name;           ///< PDB atom name ("C1'"), 1-4 characters
  char element = 'C';         ///< one-letter element symbol
  std::uint32_t residue = 0;  ///< index into Structure::residues
  glm::dvec3 position_A{0.0};
  double bfactor = 0.0;  ///< what Provenance::bfactor says
};

/// Where a structure comes from (the REMARK lines of PDB, the `_synopset` items of mmCIF).
struct Provenance {
  std::string dataset;
  std::size_t frame = 0;
  std::int64_t step = 0;
  std::string model;    ///< "oxdna2" / "oxdna1"
  std::string units;    ///< the coordinates' units and frame, e.g. kDisplayFrameUnits
  std::string bfactor;  ///< what the B-factor column holds, e.g. kStatusBFactors
};

/// Units and frame of the structures built from scenes (frame_structure.hpp).
inline constexpr const char* kDisplayFrameUnits =
    "Angstrom (oxDNA length unit x 8.518), display frame (pbc center: strands whole, centred on their "
    "mean, rotated into the design's principal axes)";

/// Chains, residues and atoms, in file order: chains in order, each chain's residues 5' -> 3', each
/// residue's atoms in template order.
struct Structure {
  std::vector<Chain> chains;
  std::vector<Residue> residues;
  std::vector<Atom> atoms;
  Provenance provenance;
};

/// The id of the chain at `index` (0-based): A-Z, a-z, 0-9 for the first 62 chains (what PDB's one
/// column holds), then two characters of the same alphabet (AA, AB, ...), then three, and so on.
std::string chain_id(std::size_t index);

/// A structure a format cannot hold (PDB: too many atoms or chains, coordinates too far out); what()
/// says why and which format can.
class FormatLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace synopset::structure
