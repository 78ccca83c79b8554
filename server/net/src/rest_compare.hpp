#pragma once
// Private: REST `compare` (README "Comparing runs"), a thin layer over analysis::compare_runs.
#include <cstddef>
#include <map>
#include <string>

#include "synopset/net/dataset_registry.hpp"
#include "synopset/net/http_types.hpp"
#include "synopset/protocol/limits.hpp"

namespace synopset::net {

/// Datasets one comparison takes (limits.json `compare`, as `hello.compare`).
inline constexpr std::size_t kMinCompared = protocol::limits::kMinCompareDatasets,
                             kMaxCompared = protocol::limits::kMaxCompareDatasets;
/// Most buckets one comparison answers.
inline constexpr std::size_t kMaxCompareBuckets = 10000;

/// `GET /api/compare?datasets=A,B[&clock=step|fraction][&buckets=K][&format=json|csv]`: the runs' SynopBond
/// tables on one clock in K buckets (default 100) with each run's milestones. 400 `bad_query` or
/// `bad_dataset_id` for a bad query, 404 for an unknown dataset, 503 with `Retry-After` while a dataset
/// loads (`not_ready`) or its table is being computed (`bonds_incomplete`), 400 `not_comparable` when the
/// strand counts differ (naming both).
HttpResponse compare(const DatasetRegistry& datasets, const std::map<std::string, std::string>& query);

}  // namespace synopset::net
