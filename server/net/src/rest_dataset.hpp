#pragma once
// Private: the REST endpoints of one dataset (SPEC §5), called by handle_request once the dataset is
// ready.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "synopset/net/dataset.hpp"
#include "synopset/net/http_types.hpp"

namespace synopset::net {

/// Reads an optional non-negative integer query parameter; false (with error) when malformed.
bool parse_size(const std::map<std::string, std::string>& query, const char* key, std::size_t& out,
                std::string& error);

/// Null when the dataset is ready; else the error to answer: 500 `dataset_failed` with its error, or 503
/// `not_ready` with `Retry-After: 1` while it is being loaded.
std::optional<HttpResponse> dataset_unavailable(const Dataset& d);

/// Null when `frame` is indexed; else the error to answer: while the index is still being built, 503
/// `frame_not_indexed` with `Retry-After: 1` (the frame may exist: ask again), else 404 `no_such_frame`.
std::optional<HttpResponse> frame_missing(const Dataset& d, std::size_t frame);

nlohmann::json dataset_summary(const Dataset& d);
nlohmann::json events_json(const Dataset& d);
/// The dataset's metadata; `cors_origins` tells the page which other sites may read the REST API
/// (the page offers "Open in oxView" when oxView's is among them).
HttpResponse dataset_metadata(const Dataset& d, const std::vector<std::string>& cors_origins);
HttpResponse dataset_strands(const Dataset& d);
HttpResponse frame_bonds(const Dataset& d, std::size_t frame);
HttpResponse synopbond(const Dataset& d, const std::map<std::string, std::string>& query);
HttpResponse stats(const Dataset& d, const std::map<std::string, std::string>& query);
HttpResponse events(const Dataset& d);

}  // namespace synopset::net
