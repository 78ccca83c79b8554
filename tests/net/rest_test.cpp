// REST answers on a real dataset (the paper authors' sample), through handle_request: no sockets.
#include <array>
#include <cstdio>
#include <memory>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "synopset/renderer/colours.hpp"
#include "temp_dir.hpp"
#include "test_data.hpp"

using namespace synopset::net;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string run_command(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  REQUIRE(p);
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p.get())) > 0) out.append(buf.data(), n);
  return out;
}

struct SnodinServer {
  synopset::testing::TempDir cache;
  DatasetRegistry registry;
  Metrics metrics;
  ApiContext ctx{registry, metrics, {}};
  std::shared_ptr<Dataset> dataset;
  SnodinServer() {
    DatasetOptions o;
    o.cache_dir = cache.path();
    dataset = std::make_shared<Dataset>(discover_dataset(synopset::test::shared_data("snodin-plane-37C")), o);
    registry.add(dataset);
    registry.start_all();
    REQUIRE(dataset->wait_ready(std::chrono::seconds(120)));
    REQUIRE(dataset->table()->wait(std::chrono::seconds(120)));
  }
  HttpResponse get(const std::string& target) {
    auto r = handle_request({"GET", target}, ctx);
    REQUIRE(std::holds_alternative<HttpResponse>(r));
    return std::get<HttpResponse>(r);
  }
  json get_json(const std::string& target, int status = 200) {
    auto r = get(target);
    INFO(target << " -> " << r.body.substr(0, 300));
    REQUIRE(r.status == status);
    return json::parse(r.body);
  }
};

const std::string kBase = "/api/datasets/snodin-plane-37C";

}  // namespace

TEST_CASE("dataset metadata, strands and one frame's bonds", "[net][rest]") {
  SnodinServer s;
  auto list = s.get_json("/api/datasets");
  REQUIRE(list.at("datasets").size() == 1);
  CHECK(list["datasets"][0].at("id") == "snodin-plane-37C");
  auto meta = s.get_json(kBase);
  CHECK(meta.at("frames") == 10);
  CHECK(meta.at("nucleotides") == 768);
  CHECK(meta.at("strands") == 13);
  CHECK(meta.at("design_source") == "dance");
  CHECK(meta.at("first_step") == 1000);
  CHECK(meta.at("progress").at("bonds").at("complete") == true);
  auto strands = s.get_json(kBase + "/strands").at("strands");
  REQUIRE(strands.size() == 13);
  CHECK(strands[0].at("length") == 384);
  CHECK(strands[1].at("sequence").get<std::string>().size() == 32);
  // Identity colours as drawn: the generated ones (a classic topology has no color=), none of them
  // close to a status colour (the old Tableau palette made strand 4 red).
  for (std::size_t k = 0; k < 13; ++k) {
    const std::string hex = strands[k].at("colour");
    CHECK(hex == synopset::renderer::to_hex(synopset::renderer::strand_colour(k)));
    CHECK(synopset::renderer::delta_e_from_statuses(
              synopset::renderer::from_rgb24(std::uint32_t(std::stoul(hex.substr(1), nullptr, 16)))) >= 20.0);
  }
  auto bonds = s.get_json(kBase + "/frames/0/bonds");
  CHECK(bonds.at("frame") == 0);
  CHECK(bonds.at("step") == 1000);
  CHECK(bonds.at("status").size() == 768);
  CHECK(bonds.at("strands").size() == 13);
  CHECK_FALSE(bonds.at("pairs").empty());
  for (const auto& p : bonds["pairs"]) CHECK(p[0].get<int>() < p[1].get<int>());
  // The per-strand counts of the frame agree with the SynopBond table's first row.
  auto row = s.get_json(kBase + "/synopbond?from=0&to=1").at("frames").at(0).at("bonded");
  for (std::size_t k = 0; k < 13; ++k) CHECK(bonds["strands"][k].at("bonded") == row[k]);
}

TEST_CASE("REST synopbond equals `synopset bonds` for the same dataset", "[net][rest]") {
  SnodinServer s;
  const fs::path d = synopset::test::shared_data("snodin-plane-37C");
  synopset::testing::TempDir cli_cache;  // its own cache: the CLI must compute, not reuse the server's
  const std::string cli = std::string(SYNOPSET_BINARY) + " bonds " + (d / "generated.top").string() + " " +
                          (d / "trajectory_sim_10Frame.dat").string() + " --design " +
                          (d / "sim_10Frame.dance").string() + " --cache-dir " + cli_cache.path().string();
  const auto csv = run_command(cli + " --format csv");
  REQUIRE_FALSE(csv.empty());
  auto rest_csv = s.get(kBase + "/synopbond?format=csv");
  CHECK(rest_csv.content_type == "text/csv");
  CHECK(rest_csv.body == csv);
  const auto cli_json = json::parse(run_command(cli + " --format json"));
  const auto rest = s.get_json(kBase + "/synopbond");
  CHECK(rest.at("frames") == cli_json.at("frames"));
  CHECK(rest.at("strand_lengths") == cli_json.at("strand_lengths"));
  CHECK(rest.at("design_source") == cli_json.at("design_source"));
}

TEST_CASE("synopbond buckets, stats and events", "[net][rest]") {
  SnodinServer s;
  auto b = s.get_json(kBase + "/synopbond?stride=5");
  REQUIRE(b.at("buckets").size() == 2);
  CHECK(b["buckets"][0].at("frame_from") == 0);
  CHECK(b["buckets"][0].at("frame_to") == 5);
  CHECK(b["buckets"][1].at("frame_from") == 5);
  CHECK(b["buckets"][1].at("frame_to") == 10);
  CHECK(b["buckets"][0].at("mean").size() == 13);
  const auto rows = s.get_json(kBase + "/synopbond?from=0&to=5").at("frames");
  double sum = 0;
  for (const auto& r : rows) sum += r.at("bonded")[0].get<double>();
  CHECK(b["buckets"][0]["mean"][0].get<double>() == Approx(sum / 5));
  auto csv = s.get(kBase + "/synopbond?stride=5&format=csv");
  CHECK(csv.body.rfind("frame_from,frame_to,s1,", 0) == 0);
  auto st = s.get_json(kBase + "/stats?from=2&to=8");
  REQUIRE(st.at("strands").size() == 13);
  for (const auto& x : st["strands"]) {
    CHECK(x.at("frames_counted") == 6);
    CHECK(x.at("min_fraction").get<double>() <= x.at("mean_fraction").get<double>());
    CHECK(x.at("mean_fraction").get<double>() <= x.at("max_fraction").get<double>());
    CHECK(x.at("max_fraction").get<double>() <= 1.0);
  }
  auto ev = s.get_json(kBase + "/events");
  CHECK(ev.at("events").is_array());
  CHECK(ev.at("complete") == true);
}

TEST_CASE("bad REST queries are 400/404 with JSON errors", "[net][rest]") {
  SnodinServer s;
  CHECK(s.get_json(kBase + "/synopbond?from=x", 400).at("error").at("code") == "bad_query");
  CHECK(s.get_json(kBase + "/synopbond?stride=0", 400).at("error").at("code") == "bad_query");
  CHECK(s.get_json(kBase + "/synopbond?from=8&to=2", 400).at("error").at("code") == "bad_query");
  CHECK(s.get_json(kBase + "/synopbond?format=xml", 400).at("error").at("code") == "bad_query");
  CHECK(s.get_json(kBase + "/frames/99/bonds", 404).at("error").at("code") == "no_such_frame");
  CHECK(s.get_json(kBase + "/frames/-1/bonds", 400).at("error").at("code") == "bad_frame");
  CHECK(s.get_json(kBase + "/frames/1/image?level=9", 400).at("error").at("code") == "bad_query");
  CHECK(s.get_json(kBase + "/frames/1/image?width=0", 400).at("error").at("code") == "bad_query");
  CHECK(s.get_json(kBase + "/nothing", 404).at("error").at("code") == "not_found");
  auto img =
      handle_request({"GET", kBase + "/frames/3/image?level=5.5&width=320&height=200&format=png"}, s.ctx);
  REQUIRE(std::holds_alternative<ImageRequest>(img));
  const auto& ir = std::get<ImageRequest>(img);
  CHECK(ir.frame == 3);
  CHECK(ir.level == 5.5);
  CHECK(ir.width == 320);
  CHECK(ir.png);
}
