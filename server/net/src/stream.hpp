#pragma once
// Private: one playback stream, watched by one client (private session) or several (shared session).
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "beast.hpp"
#include "client_link.hpp"
#include "comparisons.hpp"
#include "stream_policy.hpp"
#include "synopset/net/dataset.hpp"
#include "synopset/net/metrics.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/net/server_config.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/scene/scene_builder.hpp"

namespace synopset::net {

/// A stream renders one playback session for its members. Every decision (who controls, the ack
/// window, when and how to render, what to send) is its StreamPolicy's; the stream carries them out on
/// its strand: it owns the timer, the members' ClientLinks and the SceneBuilder, posts render jobs
/// to the RenderService, and reads the dataset at each tick. All public members post to the strand
/// and may be called from any thread.
class Stream : public std::enable_shared_from_this<Stream> {
 public:
  Stream(asio::any_io_executor executor, std::shared_ptr<Dataset> dataset, RenderService& render,
         Metrics& metrics, const ServerConfig& config, std::string name, bool shared,
         Comparisons& comparisons);

  void join(std::shared_ptr<ClientLink> client);
  void leave(const std::string& client_id);
  void on_message(const std::string& client_id, protocol::ClientMessage message);
  /// Periodic: new frames, progress, SynopBond refinements, events.
  void tick();
  /// A follower of a comparison: its master's snapshot (Comparisons::publish; stream_lockstep.cpp).
  void follow_master(std::shared_ptr<const MasterSnapshot> snapshot);
  /// The master of a comparison: a follower's command (Comparisons::to_master).
  void from_follower(protocol::ClientMessage message);
  const std::string& name() const { return name_; }
  bool shared() const { return shared_; }

 private:
  using Clock = std::chrono::steady_clock;
  double now_s() const;
  void do_tick();
  /// Carries out the policy's actions in order (strand).
  void execute(Actions actions);
  void run(const action::Send& a);
  void run(const action::SendSynopBond& a);
  void run(const action::SendEvents& a);
  void run(const action::SendFrame& a);
  void run(const action::SkipFrame& a);
  void run(const action::Render& a);
  void run(const action::Screenshot& a);
  void run(const action::ArmTimer& a);
  void run(const action::Pick& a);
  void run(const action::JoinCompare& a);
  void run(const action::PublishMaster& a);
  void run(const action::ToMaster& a);
  /// One time base for every stream, so that a comparison's followers evaluate their master's playback
  /// session at their own times.
  static Clock::time_point shared_epoch();
  /// Queues `text` for member `to` (empty: every member); counts error messages.
  void send_text(const std::string& to, std::shared_ptr<const std::string> text, Coalesce kind, bool error);
  std::shared_ptr<ClientLink> link(const std::string& id) const;
  std::shared_ptr<scene::SceneBuilder> builder();
  // Dataset -> messages (stream_updates.cpp).
  DatasetFacts facts() const;
  protocol::SynopBond synopbond_message(const analysis::SynopBondTable& table, int columns) const;

  asio::strand<asio::any_io_executor> strand_;
  asio::steady_timer timer_;
  std::shared_ptr<Dataset> dataset_;
  RenderService& render_;
  Metrics& metrics_;
  std::string name_;
  bool shared_;
  Comparisons& comparisons_;
  Clock::time_point epoch_ = shared_epoch();
  std::vector<std::pair<std::string, std::weak_ptr<ClientLink>>> links_;  ///< members by id
  StreamPolicy policy_;
  std::shared_ptr<scene::SceneBuilder> builder_;  ///< made on first use; used on the render thread only
  /// The topology's strands for `select`, made at the first tick that finds the dataset ready.
  mutable std::shared_ptr<const playback::StrandMap> strands_;
};

}  // namespace synopset::net
