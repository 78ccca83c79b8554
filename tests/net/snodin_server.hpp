#pragma once
// The paper authors' sample served through handle_request (no sockets), ready and its table complete.
#include <chrono>
#include <memory>
#include <string>
#include <variant>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "temp_dir.hpp"
#include "test_data.hpp"

namespace synopset::testing {

/// The sample's dataset in a registry, with its own cache directory.
struct SnodinServer {
  synopset::testing::TempDir cache;
  net::DatasetRegistry registry;
  net::Metrics metrics;
  net::ApiContext ctx{registry, metrics, {}};
  std::shared_ptr<net::Dataset> dataset;
  SnodinServer() {
    net::DatasetOptions o;
    o.cache_dir = cache.path();
    dataset = std::make_shared<net::Dataset>(
        net::discover_dataset(synopset::test::shared_data("snodin-plane-37C")), o);
    registry.add(dataset);
    registry.start_all();
    REQUIRE(dataset->wait_ready(std::chrono::seconds(120)));
    REQUIRE(dataset->table()->wait(std::chrono::seconds(120)));
  }
  net::HttpResponse get(const std::string& target) {
    auto r = net::handle_request({"GET", target}, ctx);
    // Background work (/occupancy) runs here, on the test's thread.
    if (auto* b = std::get_if<net::BackgroundRequest>(&r)) return b->work();
    REQUIRE(std::holds_alternative<net::HttpResponse>(r));
    return std::get<net::HttpResponse>(r);
  }
  nlohmann::json get_json(const std::string& target, int status = 200) {
    auto r = get(target);
    INFO(target << " -> " << r.body.substr(0, 300));
    REQUIRE(r.status == status);
    return nlohmann::json::parse(r.body);
  }
};

/// REST path of the sample's dataset.
inline const std::string kBase = "/api/datasets/snodin-plane-37C";

}  // namespace synopset::testing
