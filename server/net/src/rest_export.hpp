#pragma once
// Private: exports of one dataset for other tools (issue 24; SPEC §8): the topology and a frame's text as
// they are (oxView's files), a frame as `.oxview` JSON, and per-nucleotide status and occupancy overlays.
// Every answer carries its provenance as `X-Synopset-*` headers; JSON answers also as a `meta` object.
#include <map>
#include <string>

#include "synopset/net/dataset.hpp"
#include "synopset/net/http_types.hpp"

namespace synopset::net {

/// Frames one occupancy request may read (each is read and analysed on the request's thread).
inline constexpr std::size_t kMaxOccupancyFrames = 20000;

/// `GET /api/datasets/{id}/topology`: the topology file's bytes, as an attachment.
HttpResponse topology_file(const Dataset& d);
/// `GET .../frames/{n}/conf`: frame n's text exactly as in the trajectory (decompressed for zstd files).
HttpResponse frame_conf(const Dataset& d, std::size_t frame);
/// `GET .../frames/{n}/oxview[?color=strand|status]`: the frame as an oxView file.
HttpResponse frame_oxview(const Dataset& d, std::size_t frame,
                          const std::map<std::string, std::string>& query);
/// `GET .../frames/{n}/structure?format=pdb|cif[&strands=1,3-5][&bfactor=status|occupancy&from&to]`: the
/// frame's level-7 atoms as a PDB or mmCIF attachment (structure/frame_structure.hpp). 400 `bad_query`
/// for a bad format, bfactor, range or strand list, `range_too_large` as /occupancy, `too_large_for_pdb`
/// when PDB's columns cannot hold the structure.
HttpResponse frame_structure(const Dataset& d, std::size_t frame,
                             const std::map<std::string, std::string>& query);
/// `GET .../frames/{n}/status`: `{"meta", "status": [code per nucleotide]}` with SynopFrame's codes
/// (2 correct, -2 incorrect, -1 single_bonded, 1 single, 0 unbonded): an oxView overlay.
HttpResponse frame_status(const Dataset& d, std::size_t frame);
/// `GET /api/datasets/{id}/occupancy?from&to`: per nucleotide the fraction of frames in [from, to) in which
/// it is bonded to its design partner (`occupancy`, an oxView overlay) and bonded at all (`bonded`).
HttpResponse occupancy(const Dataset& d, const std::map<std::string, std::string>& query);

}  // namespace synopset::net
