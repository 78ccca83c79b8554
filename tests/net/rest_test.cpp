// REST answers on a real dataset (the paper authors' sample), through handle_request: no sockets.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "snodin_server.hpp"
#include "synopset/renderer/colours.hpp"

using namespace synopset::net;
using nlohmann::json;
using synopset::testing::kBase;
using synopset::testing::SnodinServer;
namespace fs = std::filesystem;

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

TEST_CASE("REST images take pbc and quality as the CLI does, and refuse other values", "[net][rest]") {
  SnodinServer s;
  auto image = [&](const std::string& query) {
    auto r = handle_request({"GET", kBase + "/frames/2/image?" + query}, s.ctx);
    REQUIRE(std::holds_alternative<ImageRequest>(r));
    return std::get<ImageRequest>(r);
  };
  CHECK(image("level=5").quality == synopset::renderer::Quality::full);  // the defaults
  CHECK(image("level=5").pbc == synopset::analysis::PbcMode::center);
  CHECK(image("quality=interactive").quality == synopset::renderer::Quality::interactive);
  CHECK(image("quality=full").quality == synopset::renderer::Quality::full);
  CHECK(image("pbc=box").pbc == synopset::analysis::PbcMode::box);
  CHECK(image("pbc=none").pbc == synopset::analysis::PbcMode::none);
  CHECK(image("pbc=centre").pbc == synopset::analysis::PbcMode::center);
  for (const char* bad : {"pbc=sideways", "pbc=", "quality=best", "quality=FULL", "quality="}) {
    INFO(bad);
    const auto j = s.get_json(kBase + "/frames/2/image?" + bad, 400);
    CHECK(j.at("error").at("code") == "bad_query");
    CHECK(j.at("error").at("message").get<std::string>().find(std::string(bad).substr(0, 3)) !=
          std::string::npos);
  }
}
