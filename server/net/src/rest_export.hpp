#pragma once
// Private: exports of one dataset for other tools (issue 24; SPEC §8): the topology and a frame's text as
// they are (oxView's files), a frame as `.oxview` JSON, per-nucleotide status overlays and atomistic
// structures (occupancy: rest_occupancy.hpp).
// Every answer carries its provenance as `X-Synopset-*` headers; JSON answers also as a `meta` object.
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "synopset/net/dataset.hpp"
#include "synopset/net/handle_request.hpp"
#include "synopset/net/http_types.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {

/// meta's fields as `X-Synopset-Key` headers (strings as they are, numbers and arrays as JSON).
void add_provenance_headers(HttpResponse& r, const nlohmann::json& meta);
/// `body` with `meta` added, as JSON, and meta as headers.
HttpResponse json_export(nlohmann::json body, const nlohmann::json& meta);
/// 500 `parse_error` with the public form of the error (the full one goes to the log).
HttpResponse parse_failed(const Dataset& d, const trajectory::ParseError& e);

/// `GET /api/datasets/{id}/topology`: the topology file's bytes, as an attachment.
HttpResponse topology_file(const Dataset& d);
/// `GET .../frames/{n}/conf`: frame n's text exactly as in the trajectory (decompressed for zstd files).
HttpResponse frame_conf(const Dataset& d, std::size_t frame);
/// `GET .../frames/{n}/oxview[?color=strand|status]`: the frame as an oxView file.
HttpResponse frame_oxview(const Dataset& d, std::size_t frame,
                          const std::map<std::string, std::string>& query);
/// `GET .../frames/{n}/structure?format=pdb|cif[&strands=1,3-5][&bfactor=status|occupancy&from&to]`: the
/// frame's level-7 atoms as a PDB or mmCIF attachment (structure/frame_structure.hpp). 400 `bad_query`
/// for a bad format, bfactor or strand list, `bad_range` as /occupancy, `too_large_for_pdb` when PDB's
/// columns cannot hold the structure. With bfactor=occupancy it is computed on the background workers
/// from the SynopBond table, as /occupancy (and answered like it while the table lacks the range).
RequestOutcome frame_structure(const std::shared_ptr<Dataset>& d, std::size_t frame,
                               const std::map<std::string, std::string>& query);
/// `GET .../frames/{n}/status`: `{"meta", "status": [code per nucleotide]}` with SynopFrame's codes
/// (2 correct, -2 incorrect, -1 single_bonded, 1 single, 0 unbonded): an oxView overlay.
HttpResponse frame_status(const Dataset& d, std::size_t frame);

}  // namespace synopset::net
