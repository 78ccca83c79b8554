// `synopset serve` as a user starts it: --config merged under the flags, SIGTERM shuts down cleanly,
// a bad config names the file and the key.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/demo/demo_writer.hpp"
#include "temp_dir.hpp"
#include "ws_client.hpp"

using namespace synopset;
using namespace synopset::testing;

namespace {

/// A loopback port bound but not listening: connecting to it is refused, and no one else gets it while
/// the socket lives.
struct ReservedPort {
  asio::io_context ioc;
  tcp::acceptor acceptor{ioc};
  ReservedPort() {
    acceptor.open(tcp::v4());
    acceptor.bind(tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  }
  unsigned short port() const { return acceptor.local_endpoint().port(); }
};

/// Starts `synopset serve ARGS...` with stdout and stderr into `log`; returns its pid.
pid_t spawn_serve(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::fopen(log.c_str(), "w");
    if (f) dup2(fileno(f), 1), dup2(fileno(f), 2);
    std::vector<char*> argv{const_cast<char*>(SYNOPSET_BINARY), const_cast<char*>("serve")};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(SYNOPSET_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

/// GET /api/health until it answers or the deadline passes.
bool wait_healthy(unsigned short port, std::chrono::seconds deadline) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (std::chrono::steady_clock::now() < end) {
    try {
      if (http_get(port, "/api/health").status == 200) return true;
    } catch (const std::exception&) {
    }
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("serve --config: file keys apply, flags win, SIGTERM stops cleanly", "[net][serve]") {
  TempDir tmp;
  demo::DemoOptions o;
  o.nucleotides = 96;
  o.frames = 20;
  o.seed = 3;
  demo::write_demo(tmp.path() / "tiny", o);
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
