#pragma once
// Private: one playback stream, watched by one client (private session) or several (shared session).
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "beast.hpp"
#include "client_link.hpp"
#include "scene_builder.hpp"
#include "synopset/net/dataset.hpp"
#include "synopset/net/metrics.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/net/server_config.hpp"
#include "synopset/playback/playback_session.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::net {

/// A stream owns a playback session and renders it for its members. The first member controls; the
/// others watch the same images. At most two frames are unacknowledged per member: a member that is
/// behind skips frames. Nothing is rendered while the view state equals the last rendered one. All
/// public members post to the stream's strand and may be called from any thread.
class Stream : public std::enable_shared_from_this<Stream> {
 public:
  static constexpr std::size_t kMaxUnacked = 2;

  Stream(asio::any_io_executor executor, std::shared_ptr<Dataset> dataset, RenderService& render,
         Metrics& metrics, const ServerConfig& config, std::string name, bool shared);

  void join(std::shared_ptr<ClientLink> client);
  void leave(const std::string& client_id);
  void on_message(const std::string& client_id, protocol::ClientMessage message);
  /// Periodic: new frames, progress, SynopBond refinements, events.
  void tick();
  const std::string& name() const { return name_; }
  bool shared() const { return shared_; }

 private:
  struct Member {
    std::weak_ptr<ClientLink> link;
    std::string id;
    bool greeted = false;  ///< hello received: frames may be sent
    int columns = 0;       ///< SynopBond columns for this client
    std::deque<std::uint32_t> unacked;
    std::uint32_t last_sent = 0;
    std::size_t synopbond_done = static_cast<std::size_t>(-1);
  };
  using Clock = std::chrono::steady_clock;
  double now_s() const;
  Member* find(const std::string& id);
  void do_message(const std::string& id, const protocol::ClientMessage& message);
  void control_message(Member& m, const protocol::ClientMessage& message);
  void send(Member& m, const protocol::ServerMessage& message);
  void broadcast(const protocol::ServerMessage& message);
  void broadcast_state();
  protocol::State state_for(const Member& m) const;
  void maybe_render();
  void schedule(double delay_s);
  void on_rendered(playback::ViewState view, std::shared_ptr<const std::vector<std::uint8_t>> frame,
                   std::string error);
  void deliver(Member& m);
  void screenshot(const std::string& id, const protocol::Screenshot& shot);
  void send_synopbond(Member& m);
  void send_progress();
  void send_events(Member* only);

  asio::strand<asio::any_io_executor> strand_;
  asio::steady_timer timer_;
  bool timer_armed_ = false;
  std::shared_ptr<Dataset> dataset_;
  RenderService& render_;
  Metrics& metrics_;
  const ServerConfig& config_;
  std::string name_;
  bool shared_;
  Clock::time_point epoch_ = Clock::now();
  std::vector<Member> members_;
  std::string controller_;
  bool ready_ = false;  ///< the dataset was ready at the last tick
  playback::PlaybackSession playback_;
  std::shared_ptr<SceneBuilder> builder_;
  bool render_in_flight_ = false;
  std::optional<playback::ViewState> last_view_;
  bool last_interactive_ = false;  ///< the last render was at interactive quality: refine when still
  double last_render_start_s_ = -1.0;
  std::uint32_t seq_ = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> last_frame_;
  std::string last_state_key_;
  double last_state_s_ = 0.0;
  std::size_t events_frames_sent_ = static_cast<std::size_t>(-1);
  double last_synopbond_s_ = -10.0;
  double last_events_s_ = -10.0;
  bool render_error_sent_ = false;
};

}  // namespace synopset::net
