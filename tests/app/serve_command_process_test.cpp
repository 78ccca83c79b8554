// `synopset serve` as a user starts it: --config merged under the flags, SIGTERM shuts down cleanly,
// a bad config names the file and the key.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../net/temp_dir.hpp"
#include "serve_process.hpp"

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

TEST_CASE("serve out of file descriptors: logs once, backs off, serves again when freed", "[net][serve]") {
  TempDir tmp;
  write_tiny_demo(tmp.path() / "tiny");
  unsigned short port = 0;
  {
    ReservedPort free;
    port = free.port();
  }
  const auto log = tmp.path() / "serve.log";
  const pid_t pid = spawn_serve({"--port", std::to_string(port), "--cache-dir",
                                 (tmp.path() / "cache").string(), (tmp.path() / "tiny").string()},
                                log, 64);
  REQUIRE(wait_healthy(port, std::chrono::seconds(60)));
  // Hold more connections than the server has descriptors left.
  asio::io_context ioc;
  std::vector<std::unique_ptr<tcp::socket>> held;
  for (int i = 0; i < 80; ++i) {
    held.push_back(std::make_unique<tcp::socket>(ioc));
    held.back()->connect({asio::ip::make_address("127.0.0.1"), port});
  }
  std::this_thread::sleep_for(500ms);
  const double cpu0 = cpu_seconds(pid);
  std::this_thread::sleep_for(2s);
  const double busy = cpu_seconds(pid) - cpu0;
  INFO("server CPU over 2 s while out of descriptors: " << busy << " s");
  CHECK(busy < 0.5);  // the accept loop spun at 80 % of a core before
  held.clear();
  CHECK(wait_healthy(port, std::chrono::seconds(30)));
  kill(pid, SIGTERM);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  const std::string text = slurp(log);
  INFO(text);
  std::size_t mentions = 0;
  for (auto at = text.find("out of file descriptors"); at != std::string::npos;
       at = text.find("out of file descriptors", at + 1))
    ++mentions;
  CHECK(mentions == 1);
  CHECK(WIFEXITED(status));
}
