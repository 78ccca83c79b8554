#include "shared_state.hpp"

#include <algorithm>

#include "synopset/protocol/messages.hpp"

namespace synopset::net {

SharedState::SharedState(ServerConfig config, DatasetRegistry& datasets, RenderService& render,
                         asio::any_io_executor executor)
    : config_(std::move(config)),
      datasets_(datasets),
      render_(render),
      videos_(std::make_unique<VideoJobs>(render_, VideoJobs::Settings{config_.video_dir, config_.video_keep},
                                          video_clients())),
      api_{datasets_,
           metrics_,
           config_.web_root,
           std::chrono::steady_clock::now(),
           limits_json(config_),
           config_.cors_origins,
           videos_.get()},
      executor_(std::move(executor)) {}

SharedState::~SharedState() {
  videos_->stop_and_remove_files();
}

VideoJobs::Clients SharedState::video_clients() {
  return {[this](const std::string& id) { return find_client(id) != nullptr; },
          [this](const std::string& id, const protocol::Progress& p) {
            if (auto c = find_client(id))
              c->send_text(std::make_shared<const std::string>(protocol::to_json(protocol::ServerMessage{p})),
                           Coalesce::video);
          }};
}

std::shared_ptr<ClientLink> SharedState::find_client(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = clients_.find(id);
  return it == clients_.end() ? nullptr : it->second.lock();
}

std::string SharedState::next_client_id() {
  return "c" + std::to_string(++next_id_);
}

std::shared_ptr<void> SharedState::open_connection() {
  if (connections_->fetch_add(1) >= config_.max_connections) {
    connections_->fetch_sub(1);
    metrics_.connections_refused_total++;
    return nullptr;
  }
  // The deleter holds the counter itself: a slot may outlive this object's other members.
  return std::shared_ptr<void>(connections_.get(), [count = connections_](void*) { count->fetch_sub(1); });
}

bool SharedState::add_client(const std::shared_ptr<ClientLink>& client) {
  std::lock_guard lock(mutex_);
  for (auto it = clients_.begin(); it != clients_.end();)
    it = it->second.expired() ? clients_.erase(it) : ++it;
  if (stopping_ || clients_.size() >= config_.max_sessions) return false;
  clients_[client->client_id()] = client;
  metrics_.sessions_active = static_cast<std::int64_t>(clients_.size());
  metrics_.sessions_total++;
  return true;
}

void SharedState::remove_client(const std::string& id) {
  std::lock_guard lock(mutex_);
  clients_.erase(id);
  metrics_.sessions_active = static_cast<std::int64_t>(clients_.size());
}

std::shared_ptr<Stream> SharedState::stream_for(const std::shared_ptr<Dataset>& dataset,
                                                const std::string& session) {
  std::lock_guard lock(mutex_);
  if (session.empty()) {
    auto s = std::make_shared<Stream>(executor_, dataset, render_, metrics_, config_,
                                      "private-" + std::to_string(++next_private_), false, comparisons_);
    private_streams_.erase(std::remove_if(private_streams_.begin(), private_streams_.end(),
                                          [](const auto& w) { return w.expired(); }),
                           private_streams_.end());
    private_streams_.push_back(s);
    return s;
  }
  const std::string key = dataset->id() + "/" + session;
  auto& slot = shared_streams_[key];
  if (!slot)
    slot =
        std::make_shared<Stream>(executor_, dataset, render_, metrics_, config_, session, true, comparisons_);
  return slot;
}

void SharedState::forget_stream(const std::shared_ptr<Stream>& stream) {
  std::lock_guard lock(mutex_);
  for (auto it = shared_streams_.begin(); it != shared_streams_.end(); ++it)
    if (it->second == stream) {
      // Only when no client still uses it (the map's reference and the caller's).
      if (stream.use_count() <= 2) shared_streams_.erase(it);
      break;
    }
}

std::vector<std::shared_ptr<Stream>> SharedState::streams() {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<Stream>> out;
  for (auto& [k, s] : shared_streams_) out.push_back(s);
  for (auto& w : private_streams_)
    if (auto s = w.lock()) out.push_back(s);
  return out;
}

std::vector<std::shared_ptr<ClientLink>> SharedState::live_clients() {
  std::vector<std::shared_ptr<ClientLink>> live;
  std::lock_guard lock(mutex_);
  for (auto& [id, w] : clients_)
    if (auto c = w.lock()) live.push_back(c);
  return live;
}

void SharedState::close_all(const std::string& reason) {
  stopping_ = true;
  for (auto& c : live_clients()) c->close(reason);
}

void SharedState::abort_all() {
  for (auto& c : live_clients()) c->abort();
}

bool SharedState::begin_background() {
  std::lock_guard lock(background_mutex_);
  if (background_ >= kMaxBackgroundRequests) return false;
  ++background_;
  return true;
}

void SharedState::end_background() {
  std::lock_guard lock(background_mutex_);
  --background_;
  background_cv_.notify_all();
}

void SharedState::drain_background() {
  std::unique_lock lock(background_mutex_);
  background_cv_.wait(lock, [&] { return background_ == 0; });
}

}  // namespace synopset::net
