#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace synopset::playback {

/// A session's playback clock. Time is continuous: position() is a frame time in [0, frames - 1]
/// (fractions are sub-frame interpolation weights). Times are seconds on any monotonic clock, passed
/// in by the caller so the clock is a pure, testable object. At high speed many frames pass between
/// two renders: the renderer shows the position at render time (frames are skipped, never queued).
/// Not thread-safe; one per session.
class PlaybackClock {
 public:
  static constexpr double kMinSpeed = 0.1;  ///< frames per second
  /// Playing between events: the set speed within this many frames of an event...
  static constexpr double kEventReach = 50.0;
  /// ...and this many times faster elsewhere, at most kMaxSkimSpeed frames per second.
  static constexpr double kSkimFactor = 20.0;
  static constexpr double kMaxSkimSpeed = 1e4;

  /// The trajectory has `frames` complete frames (it may grow; it never shrinks below the position).
  /// `expected` > frames says more are being indexed (about `expected` in all): a seek beyond the
  /// indexed frames waits for its frame instead of clamping, and playback waits at the last frame as
  /// with follow. A pending seek is taken as soon as its frame is indexed.
  void set_frame_count(std::size_t frames, double now_s, std::size_t expected = 0);
  std::size_t frame_count() const { return frames_; }
  /// The `expected` of the last set_frame_count (0: none; more than frame_count(): indexing).
  std::size_t expected_frames() const { return expected_; }
  /// The frame a seek beyond the indexed frames waits for, or -1.
  std::int64_t pending_seek() const { return pending_; }

  /// Starts playing; at the last frame (without follow) playback restarts from frame 0. With
  /// `between_events`, playback runs at the set speed within kEventReach frames of an event and
  /// kSkimFactor times faster (at most kMaxSkimSpeed) elsewhere; without events, at the faster speed.
  void play(double now_s, bool between_events = false);
  /// The frames events happen at (any order, repeats allowed); they shape playing between events.
  void set_events(const std::vector<std::int64_t>& frames, double now_s);
  void pause(double now_s);
  /// Jumps to frame (clamped; beyond the indexed frames while more are expected: the last one now,
  /// `frame` once indexed, clamped to the expected count) and keeps playing or pausing as before.
  void seek(std::int64_t frame, double now_s);
  /// Moves by delta whole frames from the current frame and pauses.
  void step(std::int64_t delta, double now_s);
  /// Frames per second, at least kMinSpeed.
  void set_speed(double frames_per_second, double now_s);
  /// With follow on, playback waits at the last frame for new frames instead of stopping.
  void set_follow(bool follow, double now_s);

  /// Brings the clock to now_s: stops at the last frame unless following. Call before reading.
  void update(double now_s);
  /// Continuous frame time at now_s (does not change the clock).
  double position(double now_s) const;
  /// Whole frame shown at now_s.
  std::int64_t frame(double now_s) const;

  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  bool follow() const { return follow_; }
  /// Whether the current (or last) play runs between events.
  bool between_events() const { return between_events_; }
  /// Frames per second that playing runs at when at `position` (the skim speed between events).
  double speed_at(double position) const;

 private:
  void anchor(double now_s);
  double last() const { return frames_ == 0 ? 0.0 : static_cast<double>(frames_ - 1); }
  bool waits_at_end() const { return follow_ || expected_ > frames_; }
  double advanced(double from, double seconds) const;
  bool near_event(double position) const;
  double skim_speed() const;
  std::size_t frames_ = 0;
  std::size_t expected_ = 0;
  std::int64_t pending_ = -1;
  bool playing_ = false;
  bool follow_ = false;
  bool between_events_ = false;
  /// Frames within kEventReach of an event, as sorted disjoint [from, to] intervals.
  std::vector<std::pair<double, double>> near_events_;
  double speed_ = 30.0;
  double anchor_time_s_ = 0.0;
  double anchor_position_ = 0.0;
};

}  // namespace synopset::playback
