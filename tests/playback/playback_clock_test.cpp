#include <catch2/catch.hpp>

#include "synopset/playback/level_animation.hpp"
#include "synopset/playback/playback_clock.hpp"

using namespace synopset::playback;

TEST_CASE("a paused clock stays put, playing advances at the speed", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(100, 0.0);
  CHECK(c.frame(10.0) == 0);
  c.set_speed(10.0, 0.0);
  c.play(1.0);
  CHECK(c.position(1.5) == Approx(5.0));
  CHECK(c.frame(2.0) == 10);
  c.set_speed(20.0, 2.0);
  CHECK(c.frame(2.5) == 20);
  c.pause(2.5);
  CHECK(c.frame(100.0) == 20);
}

TEST_CASE("high speeds skip frames instead of queueing them", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(1'000'000, 0.0);
  c.set_speed(1e4, 0.0);
  c.play(0.0);
  // Whatever the render rate, the frame shown is where the clock is: 0.05 s later, 500 frames on.
  CHECK(c.frame(0.05) == 500);
  CHECK(c.frame(0.1) == 1000);
}

TEST_CASE("playback stops at the last frame unless following", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(10, 0.0);
  c.set_speed(100.0, 0.0);
  c.play(0.0);
  c.update(1.0);
  CHECK_FALSE(c.playing());
  CHECK(c.frame(1.0) == 9);
  // Play at the end restarts from the beginning.
  c.play(2.0);
  CHECK(c.playing());
  CHECK(c.frame(2.0) == 0);
}

TEST_CASE("follow waits at the end and plays new frames from there", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(10, 0.0);
  c.set_follow(true, 0.0);
  c.set_speed(10.0, 0.0);
  c.play(0.0);
  c.update(5.0);  // reached frame 9 at t = 0.9 and waited
  CHECK(c.playing());
  CHECK(c.frame(5.0) == 9);
  c.set_frame_count(20, 5.0);
  CHECK(c.frame(5.5) == 14);
}

TEST_CASE("seek and step clamp to the trajectory, step pauses", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(50, 0.0);
  c.seek(1000, 0.0);
  CHECK(c.frame(0.0) == 49);
  c.seek(-5, 0.0);
  CHECK(c.frame(0.0) == 0);
  c.play(0.0);
  c.step(3, 0.0);
  CHECK_FALSE(c.playing());
  CHECK(c.frame(0.0) == 3);
  c.step(-10, 1.0);
  CHECK(c.frame(1.0) == 0);
  c.set_speed(0.0, 1.0);
  CHECK(c.speed() == PlaybackClock::kMinSpeed);
}

TEST_CASE("while frames are indexed, a seek beyond them waits for its frame and play waits at the end",
          "[playback][indexing]") {
  PlaybackClock c;
  c.set_frame_count(100, 0.0, 10000);  // 100 indexed of about 10,000
  c.seek(5000, 0.0);
  CHECK(c.frame(0.0) == 99);  // the last indexed frame for now
  CHECK(c.pending_seek() == 5000);
  c.set_frame_count(3000, 1.0, 10000);
  CHECK(c.frame(1.0) == 99);  // the view holds still while it waits (the page shows the progress)
  CHECK(c.pending_seek() == 5000);
  c.set_frame_count(6000, 2.0, 10000);
  CHECK(c.frame(2.0) == 5000);  // taken as soon as it is indexed
  CHECK(c.pending_seek() == -1);
  // A seek beyond the estimate waits for the estimate's last frame; another command cancels it.
  c.seek(1'000'000, 3.0);
  CHECK(c.pending_seek() == 9999);
  c.step(1, 3.0);
  CHECK(c.pending_seek() == -1);
  CHECK(c.frame(3.0) == 5999);
  c.seek(9000, 4.0);
  // The estimate was high: indexing ends at 8000 frames; the pending seek lands on the last one.
  c.set_frame_count(8000, 5.0);
  CHECK(c.pending_seek() == -1);
  CHECK(c.frame(5.0) == 7999);
  // Without indexing under way a seek clamps at once, as before.
  c.seek(9000, 6.0);
  CHECK(c.pending_seek() == -1);
  CHECK(c.frame(6.0) == 7999);
}

TEST_CASE("playing into the indexed end waits there while indexing goes on, then stops at the end",
          "[playback][indexing]") {
  PlaybackClock c;
  c.set_frame_count(10, 0.0, 100);
  c.set_speed(10.0, 0.0);
  c.play(0.0);
  c.update(5.0);
  CHECK(c.playing());
  CHECK(c.frame(5.0) == 9);
  c.set_frame_count(100, 5.0);  // indexing done
  CHECK(c.frame(5.5) == 14);
  c.update(20.0);
  CHECK_FALSE(c.playing());
  CHECK(c.frame(20.0) == 99);
}

TEST_CASE("level animation runs from the shown level to the target", "[playback]") {
  LevelAnimation a(1.0);
  a.retarget(3.0, 1000.0, LevelEasing::linear, 0.0);
  CHECK(a.value(0.0) == Approx(1.0));
  CHECK(a.value(0.5) == Approx(2.0));
  CHECK(a.value(1.0) == Approx(3.0));
  CHECK(a.animating(0.5));
  CHECK_FALSE(a.animating(1.0));
  a.retarget(1.0, 1000.0, LevelEasing::smooth, 2.0);
  CHECK(a.value(2.5) == Approx(2.0));  // smoothstep is symmetric about the midpoint
  CHECK(a.value(2.25) > 2.5);          // and slow at the start
  a.retarget(9.0, 0.0, LevelEasing::smooth, 3.0);
  CHECK(a.value(3.0) == 7.0);
}

TEST_CASE("auto level picks less detail for faster playback", "[playback]") {
  CHECK(auto_level_for_speed(1.0) == 7.0);
  CHECK(auto_level_for_speed(1e4) == 1.0);
  double prev = 8.0;
  for (double fps = 0.1; fps < 1e5; fps *= 2) {
    CHECK(auto_level_for_speed(fps) <= prev);
    prev = auto_level_for_speed(fps);
  }
}

TEST_CASE("between events: the set speed near an event, 20 times faster elsewhere", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(10'000, 0.0);
  c.set_speed(10.0, 0.0);
  c.set_events({1000, 1040, 5000}, 0.0);  // near: [950, 1090] (two merged) and [4950, 5050]
  c.play(0.0, true);
  CHECK(c.between_events());
  // From 0 to 950 at 200 frames/s: 4.75 s.
  CHECK(c.position(1.0) == Approx(200.0));
  CHECK(c.speed_at(200.0) == Approx(200.0));
  CHECK(c.position(4.75) == Approx(950.0));
  // Then the merged stretch near the two events at 10 frames/s: 14 s.
  CHECK(c.position(5.75) == Approx(960.0));
  CHECK(c.speed_at(1000.0) == Approx(10.0));
  CHECK(c.position(4.75 + 14.0) == Approx(1090.0));
  // Fast again up to 4950 (19.3 s), slow over 100 frames (10 s), fast to the end.
  CHECK(c.position(18.75 + 19.3) == Approx(4950.0));
  CHECK(c.position(18.75 + 19.3 + 5.0) == Approx(5000.0));
  // update() re-anchors on the way; the positions stay the same.
  for (double t = 0.0; t < 43.05; t += 0.37) c.update(t);
  CHECK(c.position(43.05) == Approx(5000.0));
  CHECK(c.position(48.05 + 1.0) == Approx(5250.0));
  // The end still stops playback.
  c.update(1000.0);
  CHECK_FALSE(c.playing());
  CHECK(c.frame(1000.0) == 9999);
}

TEST_CASE("between events: at most 10^4 frames/s, plain play is unchanged", "[playback]") {
  PlaybackClock c;
  c.set_frame_count(1'000'000, 0.0);
  c.set_speed(2000.0, 0.0);
  c.set_events({900'000}, 0.0);
  c.play(0.0, true);
  CHECK(c.position(1.0) == Approx(1e4));  // 20 × 2000 capped
  c.play(1.0);                            // playing again without: the set speed everywhere
  CHECK_FALSE(c.between_events());
  CHECK(c.position(2.0) == Approx(12'000.0));
  // Without any event, between-events play runs fast throughout.
  PlaybackClock d;
  d.set_frame_count(10'000, 0.0);
  d.set_speed(5.0, 0.0);
  d.play(0.0, true);
  CHECK(d.position(2.0) == Approx(200.0));
  // A slow speed is never slowed further: 20 × 0.1 = 2 frames/s.
  d.set_speed(0.1, 2.0);
  CHECK(d.position(3.0) == Approx(202.0));
}
