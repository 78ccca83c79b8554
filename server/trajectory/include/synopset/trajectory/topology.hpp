#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace synopset::trajectory {

/// Base type codes as oxDNA numbers them: A = 0, G = 1, C = 2, T = U = 3. Custom integer types keep
/// their value; two bases can pair when their types add up to 3.
enum BaseType : int { kBaseA = 0, kBaseG = 1, kBaseC = 2, kBaseT = 3 };

/// One strand. `nucleotides` lists its global indices in file (topology) order; `five_to_three` lists
/// the same indices from the 5' end to the 3' end (the drawing order; the "head" is the 5' end).
struct Strand {
  int id = 0;  ///< 1-based, as in the file
  bool circular = false;
  bool rna = false;
  std::vector<std::int32_t> nucleotides;    ///< file order (classic: 3'->5', new format: 5'->3')
  std::vector<std::int32_t> five_to_three;  ///< 5' -> 3'
  /// `color=` of a new-format strand line as 0xRRGGBB (`#rrggbb`, or oxView's integer); whether it is
  /// drawn is the colour system's decision (renderer/colours.hpp).
  std::optional<std::uint32_t> colour;
  std::size_t line = 0;  ///< 1-based line of the strand in a new-format file; 0 for the classic format
};

/// The topology model both formats read into. Every nucleotide index is the 0-based row index of the
/// file ("global index"), the index used by trajectories, pairs files, outputs and the protocol.
struct Topology {
  std::vector<int> base_type;                 ///< per nucleotide, see BaseType
  std::vector<char> base_letter;              ///< per nucleotide: 'A','C','G','T','U', or '?' for custom
  std::vector<std::int32_t> strand_of;        ///< per nucleotide: 0-based index into `strands`
  std::vector<std::int32_t> index_in_strand;  ///< per nucleotide: position in Strand::nucleotides
  std::vector<std::int32_t> n3;               ///< per nucleotide: 3' neighbour (global index) or -1
  std::vector<std::int32_t> n5;               ///< per nucleotide: 5' neighbour (global index) or -1
  std::vector<Strand> strands;
  bool new_format = false;  ///< true for the `N S 5->3` format

  std::size_t size() const { return base_type.size(); }
  std::size_t strand_count() const { return strands.size(); }
  /// Sequence of strand s (0-based) 5'->3' as letters.
  std::string sequence_5to3(std::size_t s) const;
  /// True when p and q are direct backbone neighbours (either direction).
  bool backbone_neighbours(std::int32_t p, std::int32_t q) const { return n3[p] == q || n5[p] == q; }
};

/// Parses either topology format from text; `file` names it in errors. Throws ParseError.
Topology parse_topology(std::string_view text, const std::string& file);
/// Reads and parses a topology file. Throws ParseError (also when the file cannot be read).
Topology read_topology(const std::filesystem::path& path);

}  // namespace synopset::trajectory
