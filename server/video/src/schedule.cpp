#include "synopset/video/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "synopset/playback/playback_session.hpp"

namespace synopset::video {
namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

playback::CameraControl control_of(const CameraKey& k) {
  playback::CameraControl c;
  c.yaw = radians(k.yaw_deg);
  c.pitch = radians(k.pitch_deg);
  c.zoom = k.zoom;
  return c;
}

void check_segment_frames(const Segment& s, std::size_t i, std::size_t trajectory_frames) {
  const std::string path = "segments[" + std::to_string(i) + "]";
  const auto frames = static_cast<std::int64_t>(trajectory_frames);
  if (s.from >= frames)
    throw TourError(path + ".from: " + std::to_string(s.from) + " is beyond the trajectory's " +
                    std::to_string(frames) + " frames (0-based)");
  if (s.to > frames)
    throw TourError(path + ".to: " + std::to_string(s.to) + " is beyond the trajectory's " +
                    std::to_string(frames) + " frames (to is exclusive, at most " + std::to_string(frames) +
                    ")");
}

}  // namespace

std::size_t segment_frames(const Segment& segment, double fps) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(segment.seconds() * fps)));
}

playback::CameraControl camera_at(const std::vector<CameraKey>& keys, double t_s) {
  if (keys.empty()) return {};
  if (t_s <= keys.front().t_s) return control_of(keys.front());
  if (t_s >= keys.back().t_s) return control_of(keys.back());
  const auto next =
      std::upper_bound(keys.begin(), keys.end(), t_s, [](double t, const CameraKey& k) { return t < k.t_s; });
  const CameraKey& a = *(next - 1);
  const CameraKey& b = *next;
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  CameraKey k;
  k.yaw_deg = a.yaw_deg + w * (b.yaw_deg - a.yaw_deg);
  k.pitch_deg = a.pitch_deg + w * (b.pitch_deg - a.pitch_deg);
  k.zoom = a.zoom + w * (b.zoom - a.zoom);
  return control_of(k);
}

Schedule::Schedule(const Tour& tour, std::size_t trajectory_frames) : tour_(tour) {
  for (std::size_t i = 0; i < tour.segments.size(); ++i) {
    check_segment_frames(tour.segments[i], i, trajectory_frames);
    first_.push_back(total_);
    total_ += segment_frames(tour.segments[i], tour.fps);
  }
  first_.push_back(total_);
}

double Schedule::duration_s() const {
  return static_cast<double>(total_) / tour_.fps;
}

VideoFrame Schedule::at(std::size_t k) const {
  const auto next = std::upper_bound(first_.begin(), first_.end(), k);
  VideoFrame f;
  f.segment = static_cast<std::size_t>(next - first_.begin()) - 1;
  const Segment& s = tour_.segments.at(f.segment);
  const double local_s = static_cast<double>(k - first_[f.segment]) / tour_.fps;
  // Played frames as playback draws them; a held frame is the whole frame `from`.
  const double position = static_cast<double>(s.from) + local_s * s.speed;
  const playback::FramePosition p = playback::playing_position(position, s.from == s.to ? 0.0 : s.speed);
  f.frame = p.frame;
  f.sub_frame = p.sub_frame;
  f.level = s.level + (s.to_level - s.level) * local_s / s.seconds();
  f.camera = camera_at(s.camera, local_s);
  f.time_s = static_cast<double>(k) / tour_.fps;
  f.caption = &s.caption;
  return f;
}

}  // namespace synopset::video
