#include <catch2/catch.hpp>

#include <cmath>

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
