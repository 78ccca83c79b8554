#include "synopset/renderer/transition_animator.hpp"

#include <algorithm>

namespace synopset::renderer {

bool parse_easing(std::string_view text, Easing& out) {
  if (text == "linear") {
    out = Easing::linear;
    return true;
  }
  if (text == "smooth") {
    out = Easing::smooth;
    return true;
  }
  return false;
}

float ease(Easing e, float u) {
  const float x = std::clamp(u, 0.0f, 1.0f);
  return e == Easing::linear ? x : x * x * (3.0f - 2.0f * x);
}

LevelAnimator::LevelAnimator(float level)
    : start_level_(std::clamp(level, 1.0f, 7.0f)), target_(start_level_) {}

void LevelAnimator::go_to(float target, double duration_ms, Easing easing, double now_ms) {
  start_level_ = level_at(now_ms);
  target_ = std::clamp(target, 1.0f, 7.0f);
  start_ms_ = now_ms;
  duration_ms_ = std::max(duration_ms, 0.0);
  easing_ = easing;
}

float LevelAnimator::level_at(double now_ms) const {
  if (duration_ms_ <= 0.0 || now_ms >= start_ms_ + duration_ms_) return target_;
  if (now_ms <= start_ms_) return start_level_;
  const float u = static_cast<float>((now_ms - start_ms_) / duration_ms_);
  const float e = ease(easing_, u);
  return start_level_ + (target_ - start_level_) * e;
}

bool LevelAnimator::animating(double now_ms) const {
  return now_ms < start_ms_ + duration_ms_;
}

}  // namespace synopset::renderer
