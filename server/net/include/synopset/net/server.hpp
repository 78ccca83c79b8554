#pragma once
#include <memory>
#include <string>

#include "synopset/net/dataset_registry.hpp"
#include "synopset/net/metrics.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/net/server_config.hpp"

namespace synopset::net {

/// The SynopSet server: Beast HTTP + WebSocket on one port (SPEC §5), REST, static web client,
/// per-session streams, shared sessions, periodic re-indexing of growing trajectories. The registry
/// and render service must outlive it.
class Server {
 public:
  Server(ServerConfig config, DatasetRegistry& datasets, RenderService& render);
  /// Stops (if running) and joins the I/O threads.
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds and starts the I/O threads. Throws std::runtime_error naming the address on failure.
  void start();
  /// The bound port (useful with port 0).
  unsigned short port() const;
  /// Closes every session with `reason`, stops accepting and joins the threads. Idempotent.
  void stop(const std::string& reason = "server shutting down");
  /// Catches SIGINT and SIGTERM from now on instead of letting them end the process; call it before
  /// start() so that a signal arriving once the server answers is never lost. Idempotent.
  void catch_signals();
  /// Blocks until SIGINT or SIGTERM (one caught since catch_signals() counts), then stop(). Returns
  /// the signal number.
  int run_until_signal();
  Metrics& metrics();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace synopset::net
