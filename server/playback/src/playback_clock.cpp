#include "synopset/playback/playback_clock.hpp"

#include <algorithm>
#include <cmath>

namespace synopset::playback {

void PlaybackClock::anchor(double now_s) {
  anchor_position_ = position(now_s);
  anchor_time_s_ = now_s;
}

void PlaybackClock::set_frame_count(std::size_t frames, double now_s, std::size_t expected) {
  anchor(now_s);
  frames_ = frames;
  expected_ = expected;
  anchor_position_ = std::clamp(anchor_position_, 0.0, last());
  if (pending_ >= 0 && (static_cast<double>(pending_) <= last() || expected_ <= frames_)) {
    anchor_position_ = std::clamp(static_cast<double>(pending_), 0.0, last());
    pending_ = -1;
  }
}

void PlaybackClock::play(double now_s) {
  update(now_s);
  if (playing_) return;
  anchor(now_s);
  if (!waits_at_end() && anchor_position_ >= last()) anchor_position_ = 0.0;
  playing_ = frames_ > 1 || waits_at_end();
}

void PlaybackClock::pause(double now_s) {
  anchor(now_s);
  // Pausing mid-frame snaps to the frame on screen, so step and readouts agree with the image.
  anchor_position_ = std::floor(anchor_position_);
  playing_ = false;
}

void PlaybackClock::seek(std::int64_t frame, double now_s) {
  anchor_time_s_ = now_s;
  anchor_position_ = std::clamp(static_cast<double>(frame), 0.0, last());
  pending_ = -1;
  if (expected_ > frames_ && static_cast<double>(frame) > last())
    pending_ = std::min<std::int64_t>(frame, static_cast<std::int64_t>(expected_) - 1);
}

void PlaybackClock::step(std::int64_t delta, double now_s) {
  const double target = static_cast<double>(this->frame(now_s) + delta);
  playing_ = false;
  pending_ = -1;
  anchor_time_s_ = now_s;
  anchor_position_ = std::clamp(target, 0.0, last());
}

void PlaybackClock::set_speed(double frames_per_second, double now_s) {
  anchor(now_s);
  speed_ = std::isfinite(frames_per_second) ? std::max(kMinSpeed, frames_per_second) : kMinSpeed;
}

void PlaybackClock::set_follow(bool follow, double now_s) {
  anchor(now_s);
  follow_ = follow;
}

void PlaybackClock::update(double now_s) {
  if (!playing_) return;
  const double unclamped = anchor_position_ + speed_ * (now_s - anchor_time_s_);
  if (unclamped < last()) return;
  // At the end: stop, or (following, or while more frames are indexed) wait there so new frames play
  // from here, not from the future.
  anchor_time_s_ = now_s;
  anchor_position_ = last();
  if (!waits_at_end()) playing_ = false;
}

double PlaybackClock::position(double now_s) const {
  if (!playing_) return anchor_position_;
  return std::clamp(anchor_position_ + speed_ * (now_s - anchor_time_s_), 0.0, last());
}

std::int64_t PlaybackClock::frame(double now_s) const {
  return static_cast<std::int64_t>(std::floor(position(now_s)));
}

}  // namespace synopset::playback
