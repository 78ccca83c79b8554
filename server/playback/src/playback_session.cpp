#include "synopset/playback/playback_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace synopset::playback {
namespace {

constexpr double kOrbitRadiansPerPixel = 0.01;
constexpr double kPanPerPixel = 0.0015;  ///< fraction of the camera distance per CSS pixel
constexpr double kMaxPitch = 1.55;
constexpr double kAutoLevelDurationMs = 600.0;

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

PlaybackSession::PlaybackSession(std::size_t frames, double now_s) {
  clock_.set_frame_count(frames, now_s);
}

void PlaybackSession::set_frame_count(std::size_t frames, double now_s, std::size_t expected) {
  clock_.set_frame_count(frames, now_s, expected);
}

void PlaybackSession::set_events(const std::vector<std::int64_t>& frames, double now_s) {
  clock_.set_events(frames, now_s);
}

void PlaybackSession::set_strands(std::shared_ptr<const StrandMap> strands) {
  strands_ = std::move(strands);
  if (!strands_) return;
  selection_ = subtract(selection_, {{strands_->nucleotides, std::numeric_limits<std::int64_t>::max()}});
  selection_strands_ = whole_strands(selection_, *strands_);
}

Applied PlaybackSession::apply_select(const protocol::Select& m) {
  if (!strands_) return {false, false, {}, protocol::Error{"not_ready", "the strands are not known yet"}};
  auto outcome = playback::apply_select(selection_, m, *strands_, protocol::limits::kMaxSelectionRanges);
  if (outcome.error) return {false, false, {}, std::move(outcome.error)};
  selection_ = std::move(outcome.runs);
  selection_strands_ = whole_strands(selection_, *strands_);
  return {true, true, {}, {}};
}

void PlaybackSession::update(double now_s) {
  clock_.update(now_s);
  // Paused or at the end, auto level holds the level on screen: a still is no reason to change the
  // representation under the reader's eyes. Playing again resumes the speed bands.
  if (auto_level_ && clock_.playing()) {
    const double want = auto_level_for_speed(clock_.speed());
    if (want != level_.target()) level_.retarget(want, kAutoLevelDurationMs, LevelEasing::smooth, now_s);
  }
}

Applied PlaybackSession::apply_camera(const protocol::Camera& c) {
  using protocol::CameraOp;
  switch (c.op) {
    case CameraOp::orbit:
      camera_.yaw -= c.dx * kOrbitRadiansPerPixel;
      camera_.pitch = std::clamp(camera_.pitch + c.dy * kOrbitRadiansPerPixel, -kMaxPitch, kMaxPitch);
      break;
    case CameraOp::zoom:
      camera_.zoom = std::clamp(camera_.zoom * c.factor, 0.01, 100.0);
      break;
    case CameraOp::pan:
      camera_.pan_x -= c.dx * kPanPerPixel / camera_.zoom;
      camera_.pan_y += c.dy * kPanPerPixel / camera_.zoom;
      break;
    case CameraOp::reset:
      camera_ = CameraControl{};
      break;
  }
  return {false, true, {}, {}};
}

Applied PlaybackSession::apply(const protocol::ClientMessage& message, double now_s) {
  update(now_s);
  namespace p = protocol;
  const Applied both{true, true, {}, {}};
  Applied applied =
      std::visit(Overloaded{
                     [&](const p::Play& m) { return clock_.play(now_s, m.between_events), both; },
                     [&](const p::Pause&) { return clock_.pause(now_s), both; },
                     [&](const p::Seek& m) { return clock_.seek(m.frame, now_s), both; },
                     [&](const p::Step& m) { return clock_.step(m.delta, now_s), both; },
                     [&](const p::Speed& m) { return clock_.set_speed(m.frames_per_second, now_s), both; },
                     [&](const p::Follow& m) { return clock_.set_follow(m.enabled, now_s), both; },
                     [&](const p::Level& m) {
                       auto_level_ = false;  // an explicit level choice ends auto level
                       level_.retarget(m.target, m.duration_ms, m.easing, now_s);
                       return both;
                     },
                     [&](const p::Camera& m) { return apply_camera(m); },
                     [&](const p::AutoCamera& m) { return auto_camera_ = m.enabled, both; },
                     [&](const p::AutoLevel& m) {
                       auto_level_ = m.enabled;
                       update(now_s);
                       return both;
                     },
                     [&](const p::Hello& m) {
                       width_ = m.width;
                       height_ = m.height;
                       jpeg_quality_ = m.quality;
                       if (m.palette) palette_ = m.palette;
                       return Applied{false, true, {}, {}};
                     },
                     [&](const p::Resize& m) {
                       width_ = m.width;
                       height_ = m.height;
                       return Applied{false, true, {}, {}};
                     },
                     [&](const p::Quality& m) {
                       return jpeg_quality_ = m.jpeg, Applied{false, true, {}, {}};
                     },
                     [&](const p::StrandOrder& m) {
                       return strand_order_ = m.order, Applied{false, true, {}, {}};
                     },
                     [&](const p::Select& m) { return apply_select(m); },
                     [&](const p::Filter& m) { return filter_ = m.statuses, both; },
                     [&](const p::Screenshot& m) {
                       return Applied{false, false, m, {}};
                     },
                     [&](const auto&) {
                       return Applied{false, false, {}, p::Error{"not_playback", "not a playback command"}};
                     },
                 },
                 message);
  update(now_s);  // auto level reacts to play/pause/speed at once
  return applied;
}

FramePosition playing_position(double position, double frames_per_second) {
  FramePosition p;
  const double whole = std::floor(position);
  p.frame = static_cast<std::int64_t>(whole);
  if (frames_per_second <= PlaybackSession::kMaxSubFrameSpeed)
    p.sub_frame = static_cast<float>(std::floor((position - whole) * 64.0) / 64.0);
  return p;
}

ViewState PlaybackSession::view(double now_s) const {
  ViewState v;
  const double pos = clock_.position(now_s);
  v.frame = static_cast<std::int64_t>(std::floor(pos));
  if (clock_.playing()) v.sub_frame = playing_position(pos, clock_.speed_at(pos)).sub_frame;
  v.level = std::round(level_.value(now_s) * 1000.0) / 1000.0;
  v.camera = camera_;
  v.auto_camera = auto_camera_;
  v.width = width_;
  v.height = height_;
  v.jpeg_quality = jpeg_quality_;
  v.strand_order = strand_order_;
  v.palette = palette_;
  v.selection = selection_;
  v.filter = filter_;
  return v;
}

protocol::State PlaybackSession::state(double now_s) const {
  protocol::State s;
  s.playing = clock_.playing();
  s.frame = clock_.frame(now_s);
  s.frames = static_cast<std::int64_t>(clock_.frame_count());
  s.indexing = clock_.expected_frames() > clock_.frame_count();
  s.frames_estimated = static_cast<std::int64_t>(std::max(clock_.expected_frames(), clock_.frame_count()));
  if (clock_.pending_seek() >= 0) s.pending_seek = clock_.pending_seek();
  s.speed = clock_.speed();
  s.level = level_.target();
  s.auto_camera = auto_camera_;
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  s.camera = {camera_.yaw * kDegrees, camera_.pitch * kDegrees, camera_.zoom};
  s.auto_level = auto_level_;
  s.follow = clock_.follow();
  s.between_events = clock_.between_events();
  s.selection = {count(selection_), selection_strands_, selection_};
  s.filter = filter_;
  return s;
}

bool PlaybackSession::moving(double now_s) const {
  return clock_.playing() || level_.animating(now_s);
}

}  // namespace synopset::playback
