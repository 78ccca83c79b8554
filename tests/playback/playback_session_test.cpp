#include <catch2/catch.hpp>

#include "synopset/playback/playback_session.hpp"

using namespace synopset::playback;
namespace p = synopset::protocol;

TEST_CASE("commands change the view, nothing changes while paused", "[playback]") {
  PlaybackSession s(100, 0.0);
  const ViewState v0 = s.view(0.0);
  CHECK(s.view(10.0) == v0);
  CHECK_FALSE(s.moving(10.0));
  auto a = s.apply(p::Seek{42}, 1.0);
  CHECK(a.state_changed);
  CHECK(s.view(1.0).frame == 42);
  CHECK(s.state(1.0).frame == 42);
  s.apply(p::Camera{p::CameraOp::orbit, 10, 0, 1}, 2.0);
  CHECK(s.view(2.0).camera.yaw != 0.0);
  s.apply(p::Camera{p::CameraOp::reset, 0, 0, 1}, 3.0);
  CHECK(s.view(3.0).camera == CameraControl{});
  s.apply(p::Resize{640, 480}, 3.0);
  CHECK(s.view(3.0).width == 640);
}

TEST_CASE("play advances, speed changes the rate, sub-frames only when slow", "[playback]") {
  PlaybackSession s(1000, 0.0);
  s.apply(p::Speed{10.0}, 0.0);
  s.apply(p::Play{}, 0.0);
  CHECK(s.moving(0.5));
  CHECK(s.view(1.05).frame == 10);
  CHECK(s.view(1.05).sub_frame == Approx(0.5f).margin(1.0 / 64));
  s.apply(p::Speed{1000.0}, 2.0);
  CHECK(s.view(2.1).frame == 120);
  CHECK(s.view(2.1005).sub_frame == 0.0f);
  CHECK(s.state(2.1).speed == 1000.0);
}

TEST_CASE("level messages animate, auto level follows speed", "[playback]") {
  PlaybackSession s(1'000'000, 0.0);
  s.apply(p::Level{5.0, 1000.0, p::Easing::linear}, 0.0);
  CHECK(s.view(0.5).level == Approx(3.0));
  CHECK(s.state(0.5).level == 5.0);
  CHECK(s.moving(0.5));
  s.apply(p::AutoLevel{true}, 2.0);
  s.apply(p::Speed{1e4}, 2.0);
  s.apply(p::Play{}, 2.0);
  s.update(3.0);
  CHECK(s.view(10.0).level == Approx(1.0));
  CHECK(s.state(10.0).auto_level);
  s.apply(p::Pause{}, 10.0);  // paused: the level on screen stays
  s.update(20.0);
  CHECK(s.view(20.0).level == Approx(1.0));
  CHECK(s.state(20.0).auto_level);
  s.apply(p::Speed{2.0}, 20.0);  // slower, still paused: nothing changes until play
  s.update(21.0);
  CHECK(s.view(21.0).level == Approx(1.0));
  s.apply(p::Play{}, 21.0);  // playing again resumes the speed bands
  s.update(21.0);
  CHECK(s.view(30.0).level == Approx(7.0));
}

TEST_CASE("auto level holds the level at the end of playback", "[playback]") {
  PlaybackSession s(100, 0.0);
  s.apply(p::AutoLevel{true}, 0.0);
  s.apply(p::Speed{50.0}, 0.0);
  s.apply(p::Play{}, 0.0);
  s.update(0.5);
  CHECK(s.view(1.5).level == Approx(4.0));
  s.update(5.0);  // 100 frames at 50 frames/s: the end was reached at 2 s
  CHECK_FALSE(s.state(5.0).playing);
  CHECK(s.view(10.0).level == Approx(4.0));
}

TEST_CASE("screenshots are passed up, non-playback messages are refused", "[playback]") {
  PlaybackSession s(10, 0.0);
  auto a = s.apply(p::Screenshot{p::ImageFormat::png, 100, 50}, 0.0);
  REQUIRE(a.screenshot);
  CHECK(a.screenshot->width == 100);
  CHECK_FALSE(a.view_changed);
  auto b = s.apply(p::Ack{3}, 0.0);
  CHECK(b.error);
}

TEST_CASE("hello's palette reaches the view, a hello without one keeps it", "[playback]") {
  PlaybackSession s(10, 0.0);
  CHECK_FALSE(s.view(0.0).palette);
  const ViewState before = s.view(0.0);
  s.apply(p::Hello{320, 200, 70, p::ColourPalette::cvd}, 0.0);
  CHECK(s.view(0.0).palette == p::ColourPalette::cvd);
  CHECK_FALSE(s.view(0.0) == before);  // a palette change re-renders
  s.apply(p::Hello{320, 200, 70, std::nullopt}, 0.0);
  CHECK(s.view(0.0).palette == p::ColourPalette::cvd);
  s.apply(p::Hello{320, 200, 70, p::ColourPalette::standard}, 0.0);
  CHECK(s.view(0.0).palette == p::ColourPalette::standard);
}

TEST_CASE("play between events reaches the clock and the state", "[playback]") {
  PlaybackSession s(10'000, 0.0);
  s.apply(p::Speed{10.0}, 0.0);
  s.set_events({500}, 0.0);
  s.apply(p::Play{true}, 0.0);
  CHECK(s.state(0.0).between_events);
  CHECK(s.view(1.0).frame == 200);       // 20 × 10 frames/s away from the event
  CHECK(s.view(1.0).sub_frame == 0.0f);  // 200 frames/s: whole frames only
  s.apply(p::Play{}, 1.0);
  CHECK_FALSE(s.state(1.0).between_events);
}

TEST_CASE("select and filter reach the view and the state and a refused select changes nothing",
          "[playback]") {
  PlaybackSession s(10, 0.0);
  // Before the strands are known a select cannot be resolved.
  auto early = s.apply(p::Select{{1}, {}, p::SelectMode::set}, 0.0);
  REQUIRE(early.error);
  CHECK(early.error->code == "not_ready");
  // Strand 1 = [0, 4), strand 2 = [4, 10).
  s.set_strands(std::make_shared<const StrandMap>(StrandMap{10, {{{0, 4}}, {{4, 10}}}}));
  const ViewState before = s.view(1.0);
  auto a = s.apply(p::Select{{2}, {1}, p::SelectMode::set}, 1.0);
  CHECK_FALSE(a.error);
  CHECK(a.state_changed);
  CHECK(a.view_changed);
  CHECK(s.view(1.0) != before);
  CHECK(s.view(1.0).selection == NucleotideRuns{{1, 2}, {4, 10}});
  const p::State st = s.state(1.0);
  CHECK(st.selection.count == 7);
  CHECK(st.selection.strands == std::vector<int>{2});
  CHECK(st.selection.nucleotides == NucleotideRuns{{1, 2}, {4, 10}});
  auto bad = s.apply(p::Select{{3}, {}, p::SelectMode::add}, 2.0);
  REQUIRE(bad.error);
  CHECK(bad.error->code == "bad_selection");
  CHECK_FALSE(bad.view_changed);
  CHECK(s.state(2.0).selection == st.selection);
  auto f = s.apply(p::Filter{{"correct", "single"}}, 3.0);
  CHECK(f.state_changed);
  CHECK(f.view_changed);
  CHECK(s.view(3.0).filter == std::vector<std::string>{"correct", "single"});
  CHECK(s.state(3.0).filter == std::vector<std::string>{"correct", "single"});
  // Fewer nucleotides (another topology): the selection keeps what still exists.
  s.set_strands(std::make_shared<const StrandMap>(StrandMap{6, {{{0, 6}}}}));
  CHECK(s.view(4.0).selection == NucleotideRuns{{1, 2}, {4, 6}});
  CHECK(s.state(4.0).selection.strands.empty());
}
