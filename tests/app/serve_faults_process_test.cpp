// `synopset serve` with a directory it cannot serve (issue 14): the others are served, the bad one is
// listed as failed.
#include <signal.h>
#include <sys/wait.h>

#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../net/temp_dir.hpp"
#include "serve_process.hpp"
#include "test_data.hpp"

using namespace synopset;
using namespace synopset::testing;

TEST_CASE("serve: a directory with an empty trajectory fails alone", "[net][serve][faults]") {
  TempDir tmp;
  write_tiny_demo(tmp.path() / "tiny");
  std::filesystem::create_directories(tmp.path() / "empty");
  std::filesystem::copy_file(synopset::test::shared_data("snodin-plane-37C/generated.top"),
                             tmp.path() / "empty/x.top");
  std::ofstream(tmp.path() / "empty/trajectory.dat").flush();  // no manifest: nothing to call the trajectory
  unsigned short port = 0;
  {
    ReservedPort free;  // released for the server just before it starts
    port = free.port();
  }
  const auto log = tmp.path() / "serve.log";
  const pid_t pid = spawn_serve({(tmp.path() / "tiny").string(), (tmp.path() / "empty").string(), "--port",
                                 std::to_string(port), "--cache-dir", (tmp.path() / "cache").string()},
                                log);
  const bool up = wait_healthy(port, std::chrono::seconds(60));  // used to exit 1: "no trajectory found"
  INFO(slurp(log));
  CHECK(up);
  if (up) {
    const auto list = nlohmann::json::parse(http_get(port, "/api/datasets").body).at("datasets");
    REQUIRE(list.size() == 2);
    CHECK(list[0]["id"] == "tiny");
    CHECK(list[1]["id"] == "empty");
    CHECK(list[1]["progress"]["phase"] == "failed");
    CHECK_THAT(list[1]["progress"]["error"].get<std::string>(), Catch::StartsWith("empty: no trajectory"));
    CHECK(http_get(port, "/api/datasets/empty/strands").status == 500);
  }
  kill(pid, SIGTERM);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
}
