#pragma once
// Private: every decision of a stream (see Stream), without sockets, strands, timers or GL.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "client_link.hpp"
#include "lockstep.hpp"
#include "synopset/playback/playback_session.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::net {

/// What the dataset looked like at a tick, read by the caller; the policy only compares it.
struct DatasetFacts {
  bool ready = false;  ///< indexed: frames can be played
  std::size_t frames = 0;
  /// While the index is still built (frames playable as it reaches them): about how many frames the
  /// file holds; 0 once indexed.
  std::size_t frames_expected = 0;
  bool failed = false;  ///< the dataset cannot be served; `error` says why
  std::string error;
  bool has_table = false;       ///< the SynopBond table exists (SynopBond and events can be sent)
  std::size_t bonds_done = 0;   ///< frames the table has analysed
  bool bonds_complete = false;  ///< the table is complete
  protocol::Progress progress;  ///< the `progress` message as of now
  /// The topology's strands (`select` resolves against them); null until ready. The same pointer while
  /// the topology stays.
  std::shared_ptr<const playback::StrandMap> strands;
};

/// One thing the caller must do, in the order given.
namespace action {
/// Send a JSON message to member `to` (empty: every member) with the given coalescing.
struct Send {
  std::string to;
  protocol::ServerMessage message;
  Coalesce coalesce = Coalesce::none;
};
/// Send the `synopbond` message to member `to`, aggregated to `columns` columns (1..kMaxColumns;
/// fewer when the trajectory has fewer frames).
struct SendSynopBond {
  std::string to;
  int columns = 1;
};
/// Send the `events` message to member `to` (empty: every member).
struct SendEvents {
  std::string to;
};
/// Send a numbered binary frame to member `to` (the buffer is shared by every member).
struct SendFrame {
  std::string to;
  std::shared_ptr<const std::vector<std::uint8_t>> frame;
};
/// A frame was not sent to `to`: it has StreamPolicy::kMaxUnacked unacknowledged (count it).
struct SkipFrame {
  std::string to;
};
/// Render `view` at `quality`; answer with StreamPolicy::rendered. At most one is in flight.
struct Render {
  playback::ViewState view;
  renderer::Quality quality = renderer::Quality::full;
};
/// Render a full-quality screenshot of `view` for member `to` and send it to that member alone.
struct Screenshot {
  std::string to;
  playback::ViewState view;
  protocol::ImageFormat format = protocol::ImageFormat::png;
};
/// Call StreamPolicy::timer at `at_s` (stream seconds). At most one timer is armed.
struct ArmTimer {
  double at_s = 0.0;
};
/// Answer member `to`'s `pick` of image `seq` (drawn from `scene`, frame `frame`) with `picked`, then
/// call StreamPolicy::pick_done. At most one per member is in flight.
struct Pick {
  std::string to;
  protocol::Pick pick;
  std::uint32_t seq = 0;
  std::int64_t frame = 0;
  std::int64_t step = 0;
  std::shared_ptr<const renderer::Scene> scene;
};
/// Join comparison `join` (member `to`'s hello.compare); answer with StreamPolicy::compare_joined.
struct JoinCompare {
  std::string to;
  protocol::CompareJoin join;
};
/// The master of comparison `name`: hand `snapshot` to its followers (StreamPolicy::master_changed).
struct PublishMaster {
  std::string name;
  std::shared_ptr<const MasterSnapshot> snapshot;
};
/// A follower of comparison `name`: hand `message` (in the master's frames) to its master
/// (StreamPolicy::compare_message).
struct ToMaster {
  std::string name;
  protocol::ClientMessage message;
};
}  // namespace action

using Action = std::variant<action::Send, action::SendSynopBond, action::SendEvents, action::SendFrame,
                            action::SkipFrame, action::Render, action::Screenshot, action::ArmTimer,
                            action::Pick, action::JoinCompare, action::PublishMaster, action::ToMaster>;
using Actions = std::vector<Action>;

/// The decisions of one stream as a pure state machine: time (seconds since the stream began) and
/// events in, actions out, like playback::PlaybackSession::apply. It decides who controls (the first
/// member; take_control, give_control; the longest-watching member when the controller leaves), the
/// ack window (at most kMaxUnacked frames unacknowledged per member: a member that is behind skips
/// frames), when to render and at which quality (nothing while the view equals the last one rendered;
/// interactive while it changes, refined once at full quality when still), and when `state`,
/// `progress`, `synopbond`, `events`, `counts` and errors go out. Not thread-safe: the caller serialises
/// calls.
class StreamPolicy {
 public:
  static constexpr std::size_t kMaxUnacked = 2;
  static constexpr double kStateWhilePlayingS = 0.5;  ///< `state` refresh while only the frame changes
  /// A still view shown at interactive quality is drawn again at full quality after this long.
  static constexpr double kRefineAfterS = 0.25;
  static constexpr double kSynopbondIntervalS = 1.0;  ///< refinements while the analysis runs
  static constexpr double kEventsIntervalS = 2.0;
  static constexpr int kMaxColumns = 4096;  ///< SynopBond columns a member may ask for (hello.width)
  /// Images whose scenes are kept for `pick` (the newest; a member is at most kMaxUnacked behind).
  static constexpr std::size_t kPickableImages = kMaxUnacked + 2;

  struct Settings {
    std::string name;        ///< session name (`state.session`)
    std::string dataset_id;  ///< `state.dataset`
    double max_frames_per_second = 30.0;
    /// The palette of a session whose controller's hello names none (`serve --palette`).
    renderer::Palette default_palette = renderer::Palette::standard;
  };
  /// The trajectory step of a frame (only asked while the dataset is ready).
  using StepOf = std::function<std::int64_t(std::size_t frame)>;

  StreamPolicy(Settings settings, StepOf step_of);

  /// A member joined (it gets frames after its `hello`). The caller then ticks.
  Actions join(const std::string& id, double now_s);
  /// A member left (an unknown id is ignored).
  Actions leave(const std::string& id, double now_s);
  /// A parsed message from member `id`.
  Actions message(const std::string& id, const protocol::ClientMessage& message, double now_s);
  /// Periodic: the dataset's state now.
  Actions tick(const DatasetFacts& facts, double now_s);
  /// The Render in flight finished: `frame` is a frame message with sequence 0 (numbered here), or
  /// null with `error` saying why. `counts` are the status counts of the scene drawn: each member that
  /// gets this frame gets them right before it (a member that skips the frame gets neither). `scene` is
  /// the scene drawn, kept for `pick` (null: this image cannot be picked).
  Actions rendered(std::shared_ptr<std::vector<std::uint8_t>> frame, const std::string& error, double now_s,
                   std::optional<protocol::Counts> counts = std::nullopt,
                   std::shared_ptr<const renderer::Scene> scene = nullptr);
  /// The timer armed by ArmTimer fired.
  Actions timer(double now_s);
  /// The frames of the dataset's events as last sent (SendEvents): playing between events follows them.
  void events_sent(const std::vector<std::int64_t>& frames, double now_s);
  /// Member `id`'s Pick was answered: its newest pick that waited, if any, goes out now.
  Actions pick_done(const std::string& id);

  // A comparison (issue 25; stream_policy_lockstep.cpp). A stream whose controller's hello has `compare`
  // is view `index` of that comparison: view 0, the master, plays as any stream and publishes its
  // playback session after every change; every other view (a follower) draws the master's view state
  // at its own frame in lockstep (lockstep.hpp) and sends its controller's playback commands on to the
  // master.
  /// The registry's answer to JoinCompare.
  Actions compare_joined(const CompareJoined& joined, double now_s);
  /// A follower: its master published `master`.
  Actions master_changed(std::shared_ptr<const MasterSnapshot> master, double now_s);
  /// The master: a follower's controller's command (frames are the master's), applied as the controller's.
  Actions compare_message(const protocol::ClientMessage& message, double now_s);

  const std::string& controller() const { return controller_; }
  std::size_t members() const { return members_.size(); }

 private:
  struct Member {
    std::string id;
    bool greeted = false;  ///< hello received: frames may be sent
    int columns = 0;       ///< SynopBond columns for this member
    std::vector<std::uint32_t> unacked;
    std::uint32_t last_sent = 0;
    std::size_t synopbond_done = static_cast<std::size_t>(-1);
    bool picking = false;  ///< a Pick is in flight
    /// A pick that came while one was in flight: only the newest waits (a click replaces a click).
    std::optional<action::Pick> next_pick;
  };
  Member* find(const std::string& id);
  Actions take();
  void hello(Member& m, const protocol::ClientMessage& message, double now);
  /// The session's palette: the controller's hello choice, else Settings::default_palette.
  renderer::Palette palette(double now) const;
  void control_message(Member& m, const protocol::ClientMessage& message, double now);
  /// Applies a playback command; errors go to `to` (empty: nobody).
  void apply_control(const std::string& to, const protocol::ClientMessage& message, double now);
  void send(const std::string& to, protocol::ServerMessage message);
  protocol::State state_for(const Member& m, double now) const;
  /// The fields of `state` whose change is worth a message before the next periodic one.
  protocol::State state_key(double now) const;
  void broadcast_state(double now);
  void maybe_render(double now);
  void schedule(double at_s);
  void deliver(Member& m);
  void screenshot(const Member& m, const protocol::Screenshot& shot, double now);
  /// `pick` (stream_policy_pick.cpp): any member, of an image it was sent that is still kept.
  void pick(Member& m, const protocol::Pick& pick);
  void keep_for_pick(std::shared_ptr<const renderer::Scene> scene);
  void send_synopbond(Member& m);
  void send_events(const std::string& to, double now);
  void send_progress();
  playback::ViewState view_at(double now) const;

  // The comparison (stream_policy_lockstep.cpp).
  struct Compare {
    protocol::CompareJoin join;
    std::string asked_by;  ///< the member whose hello joined
    bool joined = false;   ///< the registry took it (else: its answer is awaited)
    bool retry = false;    ///< a dataset was still loading: JoinCompare again at the next tick
    protocol::CompareClock clock =
        protocol::CompareClock::step;  ///< master: its hello's; follower: the snapshot's
    std::function<std::int64_t(std::size_t)> master_step_of;  ///< followers
    std::optional<playback::PlaybackSession> master;          ///< followers: the master's, as last published
    std::int64_t stated = -1;  ///< followers: the master frame of the last `state` sent on a snapshot
  };
  void request_compare(const std::string& member, const protocol::CompareJoin& join, double now);
  void retry_compare();
  /// A joined follower that has its master's session: it draws that in lockstep.
  bool following() const;
  /// The follower's controller's playback command goes to the master instead (true: sent on).
  bool forward_to_master(const protocol::ClientMessage& message);
  /// The master: its session to the followers.
  void publish_master();
  /// What this stream shows: its own playback, or a follower's view of its master's.
  protocol::State shown_state(double now) const;
  playback::ViewState shown_view(double now) const;
  bool shown_moving(double now) const;
  bool shown_playing() const;
  void update_playback(double now);
  RunFrames own_frames() const;
  RunFrames master_frames() const;

  Settings settings_;
  StepOf step_of_;
  Actions out_;
  std::vector<Member> members_;
  std::string controller_;
  DatasetFacts facts_;  ///< as of the last tick
  bool ready_ = false;  ///< the dataset was ready at a tick
  playback::PlaybackSession playback_;
  bool timer_armed_ = false;
  bool render_in_flight_ = false;
  std::optional<playback::ViewState> last_view_;
  bool last_interactive_ = false;  ///< the last render was at interactive quality: refine when still
  double last_render_start_s_ = -1.0;
  std::uint32_t seq_ = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> last_frame_;
  std::optional<protocol::Counts> last_counts_;  ///< of last_frame_
  std::optional<protocol::State> last_state_key_;
  double last_state_s_ = 0.0;
  std::size_t events_frames_sent_ = static_cast<std::size_t>(-1);
  double last_synopbond_s_ = -10.0;
  double last_events_s_ = -10.0;
  /// The newest images' scenes for `pick`, oldest first (at most kPickableImages).
  struct Pickable {
    std::uint32_t seq = 0;
    std::int64_t frame = 0;
    std::int64_t step = 0;
    std::shared_ptr<const renderer::Scene> scene;
  };
  std::vector<Pickable> pickable_;
  std::optional<Compare> compare_;   ///< in a comparison (or joining one)
  bool render_error_sent_ = false;   ///< render_failed was sent; cleared by the next good frame
  bool dataset_error_sent_ = false;  ///< dataset_failed was sent (once per stream)
};

}  // namespace synopset::net
