#include <catch2/catch.hpp>

#include <cmath>

#include "synopset/renderer/auto_level.hpp"
#include "synopset/renderer/transition_animator.hpp"

using namespace synopset::renderer;

TEST_CASE("go to level X over D ms passes through the levels in between", "[transition][animator]") {
  LevelAnimator a(1.0f);
  a.go_to(5.0f, 1000.0, Easing::linear, 0.0);
  CHECK(a.level_at(0.0) == 1.0f);
  CHECK(a.level_at(500.0) == Approx(3.0f));
  CHECK(a.level_at(1000.0) == 5.0f);
  CHECK(a.level_at(5000.0) == 5.0f);
  CHECK(a.animating(999.0));
  CHECK_FALSE(a.animating(1000.0));
  float prev = 1.0f;
  for (int ms = 0; ms <= 1000; ms += 10) {
    const float l = a.level_at(ms);
    CHECK(l >= prev);
    CHECK(l - prev < 0.05f);  // no jump: every level between 1 and 5 is shown on the way
    prev = l;
  }
}

TEST_CASE("smooth easing starts and ends slowly and keeps the end points", "[transition][animator]") {
  CHECK(ease(Easing::smooth, 0.0f) == 0.0f);
  CHECK(ease(Easing::smooth, 1.0f) == 1.0f);
  CHECK(ease(Easing::smooth, 0.5f) == Approx(0.5f));
  CHECK(ease(Easing::smooth, 0.1f) < 0.1f);
  LevelAnimator a(7.0f);
  a.go_to(3.0f, 200.0, Easing::smooth, 100.0);
  CHECK(a.level_at(100.0) == 7.0f);
  CHECK(a.level_at(300.0) == 3.0f);
  Easing e = Easing::linear;
  CHECK(parse_easing("smooth", e));
  CHECK(e == Easing::smooth);
  CHECK_FALSE(parse_easing("bouncy", e));
}

TEST_CASE("retargeting mid-way continues from the level on screen", "[transition][animator]") {
  LevelAnimator a(1.0f);
  a.go_to(7.0f, 600.0, Easing::linear, 0.0);
  const float mid = a.level_at(300.0);
  a.go_to(2.0f, 100.0, Easing::linear, 300.0);
  CHECK(a.level_at(300.0) == mid);
  CHECK(a.level_at(400.0) == 2.0f);
  a.go_to(9.0f, 0.0, Easing::linear, 500.0);  // clamps, zero duration jumps
  CHECK(a.level_at(500.0) == 7.0f);
}

TEST_CASE("auto level: abstract at high speed, detailed at low speed", "[auto_level]") {
  CHECK(level_for_speed(5000.0f) == 1);
  CHECK(level_for_speed(500.0f) == 2);
  CHECK(level_for_speed(150.0f) == 3);
  CHECK(level_for_speed(50.0f) == 4);
  CHECK(level_for_speed(10.0f) == 5);
  CHECK(level_for_speed(3.0f) == 6);
  CHECK(level_for_speed(0.5f) == 7);
  AutoLevelSettings s;
  for (std::size_t i = 1; i < s.boundaries.size(); ++i) CHECK(s.boundaries[i] < s.boundaries[i - 1]);
}

TEST_CASE("auto level has hysteresis at every boundary", "[auto_level]") {
  AutoLevel al;
  CHECK(al.update(50.0f) == 4);
  // Hovering around the 4|5 boundary (30 frames/s) within the hysteresis band does not flicker.
  for (float v : {29.0f, 31.0f, 25.0f, 35.0f, 24.0f, 38.0f}) CHECK(al.update(v) == 4);
  CHECK(al.update(20.0f) == 5);  // clearly below 30 / 1.3
  for (float v : {31.0f, 35.0f, 38.0f}) CHECK(al.update(v) == 5);
  CHECK(al.update(40.0f) == 4);  // clearly above 30 * 1.3
  // A big jump in speed crosses several levels at once.
  CHECK(al.update(0.1f) == 7);
  CHECK(al.update(1e5f) == 1);
  AutoLevelSettings none;
  none.hysteresis = 1.0f;
  AutoLevel flick(none);
  flick.reset(4);
  CHECK(flick.update(29.0f) == 5);
  CHECK(flick.update(31.0f) == 4);
}
