// REST `synopbond` against `synopset bonds` run as a process on the same dataset.
#include <array>
#include <cstdio>
#include <memory>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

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
