#pragma once
#include <cstdint>
#include <memory>
#include <optional>

#include "synopset/playback/level_animation.hpp"
#include "synopset/playback/playback_clock.hpp"
#include "synopset/playback/selection.hpp"
#include "synopset/playback/view_state.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::playback {

/// What applying a client message did.
struct Applied {
  bool state_changed = false;                      ///< the `state` message changed: send it to every client
  bool view_changed = false;                       ///< the image may change: render when possible
  std::optional<protocol::Screenshot> screenshot;  ///< a screenshot was asked for
  std::optional<protocol::Error> error;            ///< the message was refused
};

/// A continuous frame time as drawn while playing: the whole frame and the interpolation weight
/// towards the next, quantised down to 1/64 (so equal states repeat), 0 above
/// PlaybackSession::kMaxSubFrameSpeed frames per second (fast playback shows whole frames).
struct FramePosition {
  std::int64_t frame = 0;
  float sub_frame = 0.0f;
};
/// The FramePosition of `position` (>= 0) played at `frames_per_second`.
FramePosition playing_position(double position, double frames_per_second);

/// The playback state of one stream (a private session or a shared one): clock, level animation,
/// camera, auto camera / auto level, size and quality, strand order, selection and status filter. Pure: time
/// comes in as seconds. Control commands (play, seek, level, camera, ...) are applied here; session
/// membership, `hello`, `ack` and control hand-over are the network layer's business. Not thread-safe.
class PlaybackSession {
 public:
  static constexpr double kMaxSubFrameSpeed = 60.0;  ///< above this, whole frames only

  explicit PlaybackSession(std::size_t frames = 0, double now_s = 0.0);

  /// Applies one client message.
  Applied apply(const protocol::ClientMessage& message, double now_s);
  /// The trajectory grew (or is known to have this many frames); `expected` > frames: more are being
  /// indexed (PlaybackClock::set_frame_count).
  void set_frame_count(std::size_t frames, double now_s, std::size_t expected = 0);
  /// The frames of the dataset's events, for playing between them (PlaybackClock::set_events).
  void set_events(const std::vector<std::int64_t>& frames, double now_s);
  /// The dataset's strands, which `select` resolves against (until set, `select` is refused as
  /// `not_ready`). A selection beyond the map's nucleotides loses them.
  void set_strands(std::shared_ptr<const StrandMap> strands);
  const std::shared_ptr<const StrandMap>& strands() const { return strands_; }
  /// Brings the clock to now (stops at the end, auto level follows speed).
  void update(double now_s);

  /// What to draw at now_s (step and data_version are for the caller to fill in).
  ViewState view(double now_s) const;
  /// The `state` message at now_s, without role/session/controller/client/dataset.
  protocol::State state(double now_s) const;
  /// True when the image changes by itself after now_s (playing, level animating).
  bool moving(double now_s) const;

  const PlaybackClock& clock() const { return clock_; }
  bool auto_level() const { return auto_level_; }

 private:
  Applied apply_camera(const protocol::Camera& c);
  Applied apply_select(const protocol::Select& m);
  PlaybackClock clock_;
  LevelAnimation level_;
  CameraControl camera_;
  bool auto_camera_ = true;
  bool auto_level_ = false;
  int width_ = 1280;
  int height_ = 720;
  int jpeg_quality_ = 80;
  std::vector<int> strand_order_;
  std::optional<protocol::ColourPalette> palette_;
  std::shared_ptr<const StrandMap> strands_;
  NucleotideRuns selection_;
  std::vector<int> selection_strands_;  ///< whole_strands(selection_), kept for `state`
  std::vector<std::string> filter_;
};

}  // namespace synopset::playback
