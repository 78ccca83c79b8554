#pragma once
#include "synopset/protocol/messages.hpp"

namespace synopset::playback {

/// The easing of the `level` message (one enum for the protocol and the animation).
using LevelEasing = protocol::Easing;

/// The continuous level L in [1, 7] of a session, animated from where it is towards a target over a
/// duration (SPEC §4: playback continues during transitions). A pure function of time; retargeting
/// mid-animation starts from the level shown at that moment, so the level never jumps.
class LevelAnimation {
 public:
  explicit LevelAnimation(double level = 1.0) : from_(level), to_(level) {}
  /// Animates from value(now_s) to target (clamped to [1, 7]) over duration_ms (0 = at once).
  void retarget(double target, double duration_ms, LevelEasing easing, double now_s);
  /// The level at now_s.
  double value(double now_s) const;
  double target() const { return to_; }
  /// True while value() still changes after now_s.
  bool animating(double now_s) const;

 private:
  double from_;
  double to_;
  double start_s_ = 0.0;
  double duration_s_ = 0.0;
  LevelEasing easing_ = LevelEasing::smooth;
};

/// Auto level (beyond the paper): the most detailed level that can still be read at a playback speed,
/// from the paper's reading rates (progress bar at thousands of frames/s, atomistic at a few).
double auto_level_for_speed(double frames_per_second);

}  // namespace synopset::playback
