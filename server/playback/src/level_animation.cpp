#include "synopset/playback/level_animation.hpp"

#include <algorithm>
#include <cmath>

namespace synopset::playback {

void LevelAnimation::retarget(double target, double duration_ms, LevelEasing easing, double now_s) {
  from_ = value(now_s);
  to_ = std::clamp(std::isfinite(target) ? target : 1.0, 1.0, 7.0);
  start_s_ = now_s;
  duration_s_ = std::max(0.0, duration_ms) / 1000.0;
  easing_ = easing;
}

double LevelAnimation::value(double now_s) const {
  if (duration_s_ <= 0.0 || now_s >= start_s_ + duration_s_) return to_;
  double t = std::clamp((now_s - start_s_) / duration_s_, 0.0, 1.0);
  if (easing_ == LevelEasing::smooth) t = t * t * (3.0 - 2.0 * t);
  return from_ + (to_ - from_) * t;
}

bool LevelAnimation::animating(double now_s) const {
  return duration_s_ > 0.0 && now_s < start_s_ + duration_s_ && from_ != to_;
}

double auto_level_for_speed(double fps) {
  // Thresholds in frames per second, most detailed level first.
  struct Band {
    double max_fps;
    double level;
  };
  constexpr Band kBands[] = {{4, 7}, {12, 6}, {40, 5}, {120, 4}, {400, 3}, {1500, 2}};
  for (const auto& b : kBands)
    if (fps <= b.max_fps) return b.level;
  return 1.0;
}

}  // namespace synopset::playback
