#pragma once
// Private: occupancy over any range (issue 22 item 4): `GET /api/datasets/{id}/occupancy`, answered from
// the SynopBond table's per-nucleotide store on the background workers.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "synopset/analysis/occupancy.hpp"
#include "synopset/net/dataset.hpp"
#include "synopset/net/handle_request.hpp"
#include "synopset/net/http_types.hpp"

namespace synopset::net {

/// Frames one occupancy request may read from the trajectory: those of chunks the SynopBond table has
/// not computed yet, or, with wrong_partner=true, the whole range.
inline constexpr std::size_t kMaxOccupancyReadFrames = 20000;

/// The frames [from, to) of an occupancy query: defaults 0 and the frame count, `to` clipped to it;
/// else the error answer (400 `bad_query` for a value that is not a count, `bad_range` when empty).
std::optional<HttpResponse> occupancy_range(const Dataset& d, const std::map<std::string, std::string>& query,
                                            std::size_t& from, std::size_t& to);

/// Per-nucleotide fractions over [from, to) from the dataset's SynopBond table; with `wrong_partner`
/// read from every frame of the range instead, with the most frequent wrong partners (at most
/// kMaxOccupancyReadFrames: else 400 `range_too_large`). While the table lacks frames of the range and
/// reading them would pass kMaxOccupancyReadFrames: 503 `not_computed` with Retry-After. Reads frames:
/// call it on a background worker.
std::variant<HttpResponse, analysis::Occupancy> dataset_occupancy(const Dataset& d, std::size_t from,
                                                                  std::size_t to, bool wrong_partner);

/// `GET /api/datasets/{id}/occupancy?from&to[&format=json|csv|oxview][&wrong_partner=true]`: per
/// nucleotide the fractions of frames in [from, to) correct, incorrect (incorrect or single_bonded) and
/// bonded, and with wrong_partner=true the most frequent wrong partner (-1 if none); JSON `{"from", "to",
/// "correct", "incorrect", "bonded"[, "wrong_partner"], "meta"}`, CSV one row per nucleotide, oxview
/// `{"occupancy": [correct]}` (an oxView overlay). Computed on the background workers.
RequestOutcome occupancy(const std::shared_ptr<Dataset>& d, const std::map<std::string, std::string>& query);

}  // namespace synopset::net
