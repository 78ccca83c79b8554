// REST `synopbond` against `synopset bonds` run as a process on the same dataset.
#include <array>
#include <cstdio>
#include <fstream>
#include <memory>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../net/run_server.hpp"
#include "../net/snodin_server.hpp"

using namespace synopset::testing;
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

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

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

TEST_CASE("REST occupancy equals `synopset bonds --occupancy` and its overlay", "[net][rest][occupancy]") {
  const fs::path d = synopset::test::shared_data("oxdna-runs/duplex20-melt");  // 500 frames, misbonds
  RunServer s("duplex20-melt", {}, d);
  REQUIRE(s.dataset->table()->wait(std::chrono::seconds(120)));
  synopset::testing::TempDir tmp;
  const fs::path json_out = tmp.path() / "occ.json", csv_out = tmp.path() / "occ.csv",
                 overlay_out = tmp.path() / "overlay.json";
  const std::string cli = std::string(SYNOPSET_BINARY) + " bonds " + (d / "generated.top").string() + " " +
                          (d / "trajectory.dat").string() + " --cache-dir " + (tmp.path() / "cache").string();
  const auto rows = json::parse(run_command(cli + " --format json --occupancy " + json_out.string() +
                                            " --occupancy-overlay " + overlay_out.string()));
  run_command(cli + " --occupancy " + csv_out.string() + " > /dev/null");
  for (const auto& row : rows.at("frames"))
    for (std::size_t k = 0; k < 2; ++k)
      CHECK(row["incorrect"][k].get<int>() == row["bonded"][k].get<int>() - row["correct"][k].get<int>());
  const auto cli_occ = json::parse(read_file(json_out));
  const auto rest = s.get_json(s.base + "/occupancy?wrong_partner=true");
  for (const char* key : {"from", "to", "correct", "incorrect", "bonded", "wrong_partner"}) {
    INFO(key);
    CHECK(cli_occ.at(key) == rest.at(key));
  }
  CHECK(cli_occ["meta"]["to"] == 500);
  const auto from_chunks = s.get_json(s.base + "/occupancy");  // the table's per-nucleotide store
  CHECK(from_chunks.at("correct") == rest.at("correct"));
  CHECK(from_chunks.at("incorrect") == rest.at("incorrect"));
  CHECK(read_file(csv_out) == s.get(s.base + "/occupancy?format=csv&wrong_partner=true").body);
  const auto overlay = json::parse(read_file(overlay_out));
  CHECK(overlay.size() == 1);
  CHECK(overlay.at("occupancy").size() == 40);
  CHECK(overlay == json::parse(s.get(s.base + "/occupancy?format=oxview").body));
}
