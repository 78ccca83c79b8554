#pragma once
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "synopset/protocol/limits.hpp"

namespace synopset::net {

/// Server settings. The limits are named here so tests and `--config` files can change them; their
/// defaults come from protocol/fixtures/other/limits.json (served with the effective values at /api/limits).
struct ServerConfig {
  std::string host = "127.0.0.1";
  unsigned short port = 8080;      ///< 0: any free port (see Server::port())
  std::filesystem::path web_root;  ///< static files (web-client/); empty: none
  /// Origins allowed to open a WebSocket besides the server's own (e.g. "https://lab.example").
  std::vector<std::string> allowed_origins;
  /// Origins whose pages may read REST answers (CORS; e.g. "https://sim.oxdna.org"; "*": any). Separate
  /// from `allowed_origins`; a page elsewhere still reaches the server only under an allowed host.
  std::vector<std::string> cors_origins;
  /// Host names (Host header, Origin) accepted besides 127.0.0.1, localhost, [::1] and a non-wildcard
  /// `host`; any port. Others get 403 `bad_host` (DNS rebinding). Needed with `host` 0.0.0.0.
  std::vector<std::string> allowed_hosts;
  std::size_t max_connections =
      protocol::limits::kMaxConnections;  ///< open TCP connections (HTTP and WebSocket); more are closed
  int io_threads = 2;
  std::size_t max_sessions = protocol::limits::kMaxSessions;  ///< WebSocket sessions at a time
  std::size_t max_message_bytes =
      protocol::limits::kMaxMessageBytes;  ///< a larger client message closes the session (1009)
  std::size_t max_body_bytes = protocol::limits::kMaxRequestBodyBytes;      ///< HTTP request body
  std::size_t max_header_bytes = protocol::limits::kMaxRequestHeaderBytes;  ///< HTTP request header
  std::size_t max_queued_messages =
      protocol::limits::kMaxQueuedMessages;  ///< per client; a client that stops reading is closed
  std::chrono::seconds http_timeout{30};     ///< per HTTP request
  std::chrono::seconds idle_timeout{300};    ///< a WebSocket without any traffic (pings answered) is closed
  double max_frames_per_second = 60.0;       ///< per stream
  std::chrono::milliseconds refresh_interval{1000};  ///< growing trajectories are re-indexed this often
  std::chrono::milliseconds progress_interval{250};  ///< progress / synopbond updates to clients
  /// Where video jobs' files go: a fresh directory under it (empty: the system's temp directory),
  /// removed at shutdown.
  std::filesystem::path video_dir;
  /// How long a finished video job and its file are kept.
  std::chrono::seconds video_keep{protocol::limits::kVideoKeepFilesS};
};

/// The bounds `config` enforces as JSON with the keys of protocol/fixtures/other/limits.json (equal to
/// that file for a default config): the body of `GET /api/limits`, which the page applies at start.
std::string limits_json(const ServerConfig& config);

}  // namespace synopset::net
