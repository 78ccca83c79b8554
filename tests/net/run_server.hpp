#pragma once
// One committed oxDNA run (tests/data/oxdna-runs) served through handle_request, without sockets.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "temp_dir.hpp"
#include "test_data.hpp"

namespace synopset::testing {

/// The run's dataset (or the dataset in `dir`, when given), ready, in a registry of its own; `cors` is
/// the REST CORS allow-list.
struct RunServer {
  TempDir cache;
  net::DatasetRegistry registry;
  net::Metrics metrics;
  net::ApiContext ctx{registry, metrics, {}};
  std::shared_ptr<net::Dataset> dataset;
  std::string base;  ///< "/api/datasets/ID"
  explicit RunServer(const std::string& run, std::vector<std::string> cors = {},
                     const std::filesystem::path& dir = {}) {
    ctx.cors_origins = std::move(cors);
    net::DatasetOptions o;
    o.cache_dir = cache.path();
    dataset = std::make_shared<net::Dataset>(
        net::discover_dataset(dir.empty() ? synopset::test::fixtures("oxdna-runs/" + run) : dir), o);
    registry.add(dataset);
    registry.start_all();
    REQUIRE(dataset->wait_ready(std::chrono::seconds(60)));
    base = "/api/datasets/" + dataset->id();
  }
  net::HttpResponse get(const std::string& target, const std::string& method = "GET",
                        const std::string& origin = "") {
    auto r = net::handle_request({method, target, origin}, ctx);
    // Background work (/occupancy) runs here, on the test's thread.
    if (auto* b = std::get_if<net::BackgroundRequest>(&r)) return b->work();
    REQUIRE(std::holds_alternative<net::HttpResponse>(r));
    return std::get<net::HttpResponse>(r);
  }
  /// The 200 answer's JSON (fails the test otherwise).
  nlohmann::json get_json(const std::string& target) {
    auto r = get(target);
    INFO(target << " -> " << r.body.substr(0, 300));
    REQUIRE(r.status == 200);
    return nlohmann::json::parse(r.body);
  }
};

}  // namespace synopset::testing
