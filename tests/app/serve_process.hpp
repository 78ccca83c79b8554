#pragma once
// `synopset serve` as a child process, for tests that start it the way a user does.
#include <sys/resource.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../net/ws_client.hpp"
#include "synopset/demo/demo_writer.hpp"

namespace synopset::testing {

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

/// Starts `synopset serve ARGS...` with stdout and stderr into `log` (and at most `max_files` open
/// files when not 0); returns its pid.
inline pid_t spawn_serve(const std::vector<std::string>& args, const std::filesystem::path& log,
                         rlim_t max_files = 0) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (max_files) {
      const rlimit limit{max_files, max_files};
      setrlimit(RLIMIT_NOFILE, &limit);
    }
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
inline bool wait_healthy(unsigned short port, std::chrono::seconds deadline) {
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

/// A small demo dataset (96 nt, 20 frames, seed 3) in `dir`: quick to index.
inline void write_tiny_demo(const std::filesystem::path& dir) {
  demo::DemoOptions o;
  o.nucleotides = 96;
  o.frames = 20;
  o.seed = 3;
  demo::write_demo(dir, o);
}

/// User + system CPU seconds of a process so far.
inline double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string field;
  for (int i = 1; i < 14 && in >> field; ++i) {
  }
  long utime = 0, stime = 0;
  in >> utime >> stime;
  return double(utime + stime) / double(sysconf(_SC_CLK_TCK));
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace synopset::testing
