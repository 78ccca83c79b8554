// A tour's frame-by-frame schedule (issue 23): simulation time, sub-frames, levels, camera, captions.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "synopset/playback/playback_session.hpp"
#include "synopset/video/schedule.hpp"

using namespace synopset::video;
using synopset::playback::playing_position;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Two segments: frames [0, 10) at 5 frames/s with the level 2 -> 4, then frame 10 held for 1.5 s at
/// level 4 -> 6 with a caption; 10 video frames per second.
Tour two_segments() {
  return parse_tour(R"({"fps": 10, "segments": [
      {"from": 0, "to": 10, "speed": 5, "level": 2, "to_level": 4},
      {"from": 10, "duration_s": 1.5, "level": 4, "to_level": 6, "caption": "held"}]})");
}

}  // namespace

TEST_CASE("each segment lasts (to - from) / speed or duration_s when held at fps frames a second",
          "[video]") {
  const Tour tour = two_segments();
  const Schedule s(tour, 11);
  CHECK(segment_frames(tour.segments[0], tour.fps) == 20);  // 10 frames at 5/s: 2 s
  CHECK(segment_frames(tour.segments[1], tour.fps) == 15);  // 1.5 s held
  CHECK(s.frame_count() == 35);
  CHECK(s.duration_s() == 3.5);
}

TEST_CASE("video frame k of a segment shows time from + k * speed / fps split as playback splits it",
          "[video]") {
  const Tour tour = two_segments();
  const Schedule s(tour, 11);
  for (std::size_t k = 0; k < 20; ++k) {
    INFO(k);
    const VideoFrame f = s.at(k);
    const double t = 0.0 + static_cast<double>(k) * 5.0 / 10.0;  // half a frame per video frame
    CHECK(f.segment == 0);
    CHECK(f.frame == static_cast<std::int64_t>(std::floor(t)));
    CHECK(f.sub_frame == (k % 2 == 0 ? 0.0f : 0.5f));
    CHECK(f.sub_frame == playing_position(t, 5.0).sub_frame);
    CHECK(f.level == Approx(2.0 + 2.0 * (static_cast<double>(k) / 10.0) / 2.0));
    CHECK(f.time_s == Approx(static_cast<double>(k) / 10.0));
    CHECK(f.caption->empty());
  }
  CHECK(s.at(0).level == 2.0);
  CHECK(s.at(19).frame == 9);  // [from, to): the last frame shown is to - 1 (plus half a frame)
}

TEST_CASE("a held frame stays on `from` while its level moves linearly to to_level", "[video]") {
  const Tour tour = two_segments();
  const Schedule s(tour, 11);
  for (std::size_t k = 20; k < 35; ++k) {
    INFO(k);
    const VideoFrame f = s.at(k);
    CHECK(f.segment == 1);
    CHECK(f.frame == 10);
    CHECK(f.sub_frame == 0.0f);
    CHECK(f.level == Approx(4.0 + 2.0 * (static_cast<double>(k - 20) / 10.0) / 1.5));
    CHECK(*f.caption == "held");
  }
  CHECK(s.at(20).level == 4.0);  // the transition starts where the last segment ended
}

TEST_CASE("sub-frames are quantised to 1/64 and dropped above playback's sub-frame speed", "[video]") {
  // 3 frames/s at 64 fps: 3/64 of a frame per video frame, exactly representable.
  const Tour slow = parse_tour(R"({"fps": 64, "segments": [{"from": 0, "to": 3, "speed": 3, "level": 5}]})");
  const Schedule a(slow, 3);
  CHECK(a.at(5).frame == 0);
  CHECK(a.at(5).sub_frame == 15.0f / 64.0f);
  CHECK(a.at(22).frame == 1);
  CHECK(a.at(22).sub_frame == 2.0f / 64.0f);  // 66/64
  // 120 frames/s is above PlaybackSession::kMaxSubFrameSpeed: whole frames, as playback shows them.
  const Tour fast =
      parse_tour(R"({"fps": 50, "segments": [{"from": 0, "to": 120, "speed": 120, "level": 5}]})");
  const Schedule b(fast, 120);
  CHECK(b.frame_count() == 50);
  CHECK(b.at(1).frame == 2);
  CHECK(b.at(1).sub_frame == 0.0f);
  CHECK(b.at(49).frame == 117);
}

TEST_CASE("camera keyframes are interpolated linearly in segment seconds and held outside", "[video]") {
  const std::vector<CameraKey> keys = {{1.0, 0.0, 0.0, 1.0}, {3.0, 90.0, -30.0, 3.0}};
  CHECK(camera_at({}, 2.0) == synopset::playback::CameraControl{});
  const auto before = camera_at(keys, 0.0);
  CHECK(before.yaw == 0.0);
  CHECK(before.zoom == 1.0);
  const auto mid = camera_at(keys, 2.0);
  CHECK(mid.yaw == Approx(45.0 * kDeg));
  CHECK(mid.pitch == Approx(-15.0 * kDeg));
  CHECK(mid.zoom == Approx(2.0));
  CHECK(mid.pan_x == 0.0);
  const auto after = camera_at(keys, 10.0);
  CHECK(after.yaw == Approx(90.0 * kDeg));
  CHECK(after.zoom == 3.0);
  // In a schedule the keyframes' clock restarts with each segment.
  const Tour tour = parse_tour(R"({"fps": 2, "segments": [
      {"from": 0, "duration_s": 2, "level": 1},
      {"from": 0, "duration_s": 2, "level": 1, "camera": [{"t": 0, "yaw": 0}, {"t": 1, "yaw": 40}]}]})");
  const Schedule s(tour, 1);
  CHECK(s.at(3).camera == synopset::playback::CameraControl{});  // no keyframes: the automatic camera
  CHECK(s.at(4).camera.yaw == 0.0);
  CHECK(s.at(5).camera.yaw == Approx(20.0 * kDeg));
  CHECK(s.at(6).camera.yaw == Approx(40.0 * kDeg));
}

TEST_CASE("a tour beyond the trajectory is refused naming the segment", "[video]") {
  const Tour tour = two_segments();
  CHECK_THROWS_WITH(Schedule(tour, 10),
                    Catch::StartsWith("segments[1].from: 10 is beyond the trajectory's 10 frames"));
  const Tour over = parse_tour(R"({"segments": [{"from": 0, "to": 12, "speed": 5, "level": 1}]})");
  CHECK_THROWS_WITH(Schedule(over, 11),
                    Catch::StartsWith("segments[0].to: 12 is beyond the trajectory's 11 frames"));
  CHECK_NOTHROW(Schedule(over, 12));  // `to` is exclusive
}
