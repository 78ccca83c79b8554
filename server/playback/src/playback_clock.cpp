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

void PlaybackClock::play(double now_s, bool between_events) {
  update(now_s);
  anchor(now_s);
  between_events_ = between_events;
  if (playing_) return;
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

void PlaybackClock::set_events(const std::vector<std::int64_t>& frames, double now_s) {
  anchor(now_s);
  std::vector<std::int64_t> sorted(frames);
  std::sort(sorted.begin(), sorted.end());
  near_events_.clear();
  for (const auto f : sorted) {
    const double from = static_cast<double>(f) - kEventReach, to = static_cast<double>(f) + kEventReach;
    if (!near_events_.empty() && from <= near_events_.back().second)
      near_events_.back().second = to;
    else
      near_events_.emplace_back(from, to);
  }
}

bool PlaybackClock::near_event(double position) const {
  auto it = std::upper_bound(near_events_.begin(), near_events_.end(), position,
                             [](double p, const auto& interval) { return p < interval.second; });
  return it != near_events_.end() && it->first <= position;
}

double PlaybackClock::speed_at(double position) const {
  return between_events_ && !near_event(position) ? skim_speed() : speed_;
}

double PlaybackClock::skim_speed() const {
  return std::max(speed_, std::min(kSkimFactor * speed_, kMaxSkimSpeed));
}

// The position `seconds` of playing after `from`: at one speed, or between events piecewise, at the
// set speed inside the intervals near events and at the skim speed outside them.
double PlaybackClock::advanced(double from, double seconds) const {
  if (!between_events_) return from + speed_ * seconds;
  double p = from;
  auto next = std::upper_bound(near_events_.begin(), near_events_.end(), p,
                               [](double q, const auto& interval) { return q < interval.second; });
  while (seconds > 0.0 && p < last()) {
    const bool near = next != near_events_.end() && next->first <= p;
    const double v = near ? speed_ : skim_speed();
    const double boundary = near ? next->second : next != near_events_.end() ? next->first : last();
    const double need = (boundary - p) / v;
    if (need >= seconds) return p + v * seconds;
    p = boundary;
    seconds -= need;
    if (near) ++next;
  }
  return p;
}

void PlaybackClock::set_follow(bool follow, double now_s) {
  anchor(now_s);
  follow_ = follow;
}

void PlaybackClock::update(double now_s) {
  if (!playing_) return;
  const double unclamped = advanced(anchor_position_, now_s - anchor_time_s_);
  if (unclamped < last()) {
    // Between events the walk from the anchor passes every interval since: keep it short.
    if (between_events_) anchor_time_s_ = now_s, anchor_position_ = unclamped;
    return;
  }
  // At the end: stop, or (following, or while more frames are indexed) wait there so new frames play
  // from here, not from the future.
  anchor_time_s_ = now_s;
  anchor_position_ = last();
  if (!waits_at_end()) playing_ = false;
}

double PlaybackClock::position(double now_s) const {
  if (!playing_) return anchor_position_;
  return std::clamp(advanced(anchor_position_, now_s - anchor_time_s_), 0.0, last());
}

std::int64_t PlaybackClock::frame(double now_s) const {
  return static_cast<std::int64_t>(std::floor(position(now_s)));
}

}  // namespace synopset::playback
