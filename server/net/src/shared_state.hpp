#pragma once
// Private: what every session shares — datasets, render thread, metrics, config, live streams.
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "beast.hpp"
#include "client_link.hpp"
#include "comparisons.hpp"
#include "stream.hpp"
#include "synopset/net/dataset_registry.hpp"
#include "synopset/net/handle_request.hpp"
#include "synopset/net/metrics.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/net/server_config.hpp"
#include "video_jobs.hpp"

namespace synopset::net {

/// Requests on the background workers at once, server-wide (`/occupancy`); more are answered `503 busy`.
inline constexpr int kMaxBackgroundRequests = 8;

/// Shared by listener and sessions (the chat-multi example's shared_state). Thread-safe.
class SharedState {
 public:
  SharedState(ServerConfig config, DatasetRegistry& datasets, RenderService& render,
              asio::any_io_executor executor);
  /// Ends the video jobs first (they report to clients through this object).
  ~SharedState();

  const ServerConfig& config() const { return config_; }
  DatasetRegistry& datasets() { return datasets_; }
  RenderService& render() { return render_; }
  Metrics& metrics() { return metrics_; }
  const ApiContext& api() const { return api_; }
  VideoJobs& videos() { return *videos_; }

  /// A fresh client id ("c1", "c2", ...).
  std::string next_client_id();
  /// Registers a client; false when the session limit is reached.
  bool add_client(const std::shared_ptr<ClientLink>& client);
  void remove_client(const std::string& id);
  /// The connected client with this id, or null.
  std::shared_ptr<ClientLink> find_client(const std::string& id);
  /// The stream for a new client: the named shared session's (created on first use) or a new private one.
  std::shared_ptr<Stream> stream_for(const std::shared_ptr<Dataset>& dataset, const std::string& session);
  /// Drops streams without members.
  void forget_stream(const std::shared_ptr<Stream>& stream);
  /// Every live stream (for the periodic tick).
  std::vector<std::shared_ptr<Stream>> streams();
  /// Closes every client with `reason` (copies the list under the lock, closes after releasing it).
  void close_all(const std::string& reason);
  /// Cuts every connection still open (after close_all's handshakes had their time).
  void abort_all();
  bool stopping() const { return stopping_; }
  /// A slot for one open connection, or null when config().max_connections are open. The slot is
  /// given back when its last copy goes (the HTTP session hands it on to its WebSocket session).
  std::shared_ptr<void> open_connection();
  /// Counts a request handed to the background workers (BackgroundRequest); false, not counted, when
  /// kMaxBackgroundRequests already run server-wide.
  bool begin_background();
  /// Its answer is on its way to its session.
  void end_background();
  /// Waits until no background request runs (Server::stop: their answers are posted to executors).
  void drain_background();

 private:
  /// How video jobs reach clients: find_client, then send_text with Coalesce::video.
  VideoJobs::Clients video_clients();
  /// Copies the live clients under the lock (they are called after releasing it).
  std::vector<std::shared_ptr<ClientLink>> live_clients();
  ServerConfig config_;
  DatasetRegistry& datasets_;
  RenderService& render_;
  Metrics metrics_;
  std::unique_ptr<VideoJobs> videos_;
  ApiContext api_;
  asio::any_io_executor executor_;
  std::mutex mutex_;
  std::map<std::string, std::weak_ptr<ClientLink>> clients_;
  std::map<std::string, std::shared_ptr<Stream>> shared_streams_;  // by dataset/session name
  std::vector<std::weak_ptr<Stream>> private_streams_;
  Comparisons comparisons_{datasets_};  ///< the live comparisons' views (issue 25)
  std::atomic<std::uint64_t> next_id_{0};
  std::uint64_t next_private_ = 0;  ///< under mutex_
  std::atomic<bool> stopping_{false};
  std::shared_ptr<std::atomic<std::size_t>> connections_ = std::make_shared<std::atomic<std::size_t>>(0);
  std::mutex background_mutex_;
  std::condition_variable background_cv_;
  int background_ = 0;  ///< under background_mutex_
};

}  // namespace synopset::net
