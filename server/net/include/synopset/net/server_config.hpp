#pragma once
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace synopset::net {

/// Server settings. The limits are named here so tests and `--config` files can change them.
struct ServerConfig {
  std::string host = "127.0.0.1";
  unsigned short port = 8080;      ///< 0: any free port (see Server::port())
  std::filesystem::path web_root;  ///< static files (web-client/); empty: none
  /// Origins allowed to open a WebSocket besides the server's own (e.g. "https://lab.example").
  std::vector<std::string> allowed_origins;
  /// Host names (Host header, Origin) accepted besides 127.0.0.1, localhost, [::1] and a non-wildcard
  /// `host`; any port. Others get 403 `bad_host` (DNS rebinding). Needed with `host` 0.0.0.0.
  std::vector<std::string> allowed_hosts;
  std::size_t max_connections = 512;  ///< open TCP connections (HTTP and WebSocket); more are closed
  int io_threads = 2;
  std::size_t max_sessions = 64;            ///< WebSocket sessions at a time
  std::size_t max_message_bytes = 1 << 20;  ///< a larger client message closes the session (1009)
  std::size_t max_body_bytes = 64 << 10;    ///< HTTP request body
  std::size_t max_header_bytes = 16 << 10;  ///< HTTP request header
  std::size_t max_queued_messages = 64;     ///< per client; a client that stops reading is closed
  std::chrono::seconds http_timeout{30};    ///< per HTTP request
  std::chrono::seconds idle_timeout{300};   ///< a WebSocket without any traffic (pings answered) is closed
  double max_frames_per_second = 60.0;      ///< per stream
  std::chrono::milliseconds refresh_interval{1000};  ///< growing trajectories are re-indexed this often
  std::chrono::milliseconds progress_interval{250};  ///< progress / synopbond updates to clients
};

}  // namespace synopset::net
