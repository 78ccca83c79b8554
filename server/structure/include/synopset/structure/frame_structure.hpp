#pragma once
// The structure of one frame (issue 24): the level-7 atoms exactly as the renderer places them (the
// scene pipeline's level-7 scene, renderer/atom_templates.hpp), in Angstrom, one chain per strand, with
// B-factors from the frame's statuses or the occupancy over a range of frames.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "synopset/analysis/status.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/scene/source.hpp"
#include "synopset/structure/structure.hpp"

namespace synopset::structure {

/// What the B-factor column holds.
enum class BFactor {
  status,     ///< status_bfactor of the frame's status
  occupancy,  ///< fraction of frames in [from, to) bonded to the design partner (analysis::count_occupancy)
};

/// B-factor of a status: 1.00 correct, 0.75 single (no design partner, unpaired: as designed), 0.50
/// unbonded, 0.00 incorrect and single_bonded (no design partner but paired: drawn as incorrect).
double status_bfactor(analysis::Status status);
/// The legend written into the files for BFactor::status.
inline constexpr const char* kStatusBFactors =
    "status: 1.00 correct, 0.75 single, 0.50 unbonded, 0.00 incorrect or single_bonded";

/// Parses a strand selection: comma-separated 1-based strand ids and ranges ("1,3,5-7"). Returns the ids
/// sorted, each once. Throws std::invalid_argument naming what is wrong (not a number, an empty or
/// reversed range, an id the topology does not have).
std::vector<int> parse_strand_list(std::string_view text, const trajectory::Topology& topology);

/// One export.
struct StructureRequest {
  std::size_t frame = 0;
  std::vector<int> strands;  ///< 1-based strand ids to write (written in topology order); empty: all
  BFactor bfactor = BFactor::status;
  std::size_t from = 0;  ///< occupancy frames [from, to)
  std::size_t to = 0;    ///< 0: the frame count
  /// The occupancy B-factors when the caller has them (the server: from its SynopBond table), one per
  /// nucleotide; empty: counted here by reading frames [from, to).
  std::vector<double> occupancy;
  std::string dataset;  ///< the provenance's name for the dataset
};

/// The scene pipeline's level-7 scene of `frame` (a fresh SceneBuilder, the default one-shot view: pbc
/// center). Throws like SceneBuilder::build.
renderer::Scene level7_scene(const std::shared_ptr<const scene::Source>& source, std::size_t frame);

/// The atoms of a level-7 scene: for each strand of `strands` (1-based ids; empty: all), in scene
/// order, one chain; for each of its nucleotides 5' -> 3' one residue; for each template atom of its
/// base the atom at the sphere centre level 7 draws, times kAngstromPerUnit. `bfactor` holds one value
/// per nucleotide. Provenance is left empty.
Structure structure_of_scene(const renderer::Scene& scene, const std::vector<double>& bfactor,
                             const std::vector<int>& strands);

/// The structure of one frame of `source`, with its provenance. Throws std::out_of_range (a frame
/// beyond the trajectory), std::invalid_argument (an unknown strand, an empty or out-of-range
/// occupancy range) and trajectory::ParseError (a frame that cannot be read).
Structure frame_structure(const std::shared_ptr<const scene::Source>& source,
                          const StructureRequest& request);

}  // namespace synopset::structure
