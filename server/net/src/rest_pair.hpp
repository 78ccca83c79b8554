#pragma once
// Private: `GET /api/datasets/{id}/frames/{n}/pair?i&j` (issue 22): why a pair is, or is not, bonded.
#include <map>
#include <string>

#include "synopset/net/dataset.hpp"
#include "synopset/net/http_types.hpp"

namespace synopset::net {

/// Nucleotide i's base as people read it: "A", "C", "G", "T", "U", or "type N" for a custom base.
std::string base_name(const trajectory::Topology& top, std::int32_t i);

/// `{"frame", "step", "i", "j", "model", "e_hb", "bonded", "threshold", "terms"}`: the pair's E_HB in
/// frame n and its factors (analysis::hb_terms: r_hb, f1, theta1-4/7/8 in radians, f4_theta*), from the
/// code that decides pairing. A pair that cannot bond whatever its geometry (bases not Watson-Crick
/// complementary, backbone neighbours) has e_hb 0, terms null and a `reason`. Missing, malformed or
/// out-of-range i or j, and i == j, are 400; a frame beyond the last is 404.
HttpResponse frame_pair(const Dataset& d, std::size_t frame, const std::map<std::string, std::string>& query);

}  // namespace synopset::net
