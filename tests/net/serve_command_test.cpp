// `synopset serve` as a user starts it: --config merged under the flags, SIGTERM shuts down cleanly,
// a bad config names the file and the key.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "serve_process.hpp"
#include "temp_dir.hpp"

using namespace synopset;
using namespace synopset::testing;

TEST_CASE("serve --config: file keys apply, flags win, SIGTERM stops cleanly", "[net][serve]") {
  TempDir tmp;
  write_tiny_demo(tmp.path() / "tiny");
  ReservedPort config_reserved;
  const unsigned short config_port = config_reserved.port();
  unsigned short flag_port = 0;
  {
    ReservedPort free;  // released for the server just before it starts
    flag_port = free.port();
  }
  const auto config = tmp.path() / "serve.json";
  std::ofstream(config) << nlohmann::json{{"port", config_port},
                                          {"datasets", {(tmp.path() / "tiny").string()}},
                                          {"max_sessions", 7},
                                          {"cache_dir", (tmp.path() / "cache").string()}}
                               .dump();
  const auto log = tmp.path() / "serve.log";
  const pid_t pid = spawn_serve({"--config", config.string(), "--port", std::to_string(flag_port)}, log);
  const bool up = wait_healthy(flag_port, std::chrono::seconds(60));
  INFO(slurp(log));
  REQUIRE(up);
  // The dataset came from the file, the port from the flag.
  const auto list = nlohmann::json::parse(http_get(flag_port, "/api/datasets").body).at("datasets");
  REQUIRE(list.is_array());
  REQUIRE(list.size() == 1);
  CHECK(list[0]["id"] == "tiny");
  CHECK_THROWS(http_get(config_port, "/api/health"));
  kill(pid, SIGTERM);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(slurp(log).find("server terminated (SIGTERM)") != std::string::npos);
}

TEST_CASE("serve --config: a bad file names itself and the key", "[net][serve]") {
  TempDir tmp;
  const auto config = tmp.path() / "bad.json";
  std::ofstream(config) << R"({"port": 0, "colour": "blue"})";
  const auto log = tmp.path() / "serve.log";
  const pid_t pid = spawn_serve({"--config", config.string()}, log);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) != 0);
  const std::string text = slurp(log);
  INFO(text);
  CHECK(text.find(config.string()) != std::string::npos);
  CHECK(text.find("unknown key 'colour'") != std::string::npos);
}
