// The comparison clock (issue 25) without sockets: the frame mapping of lockstep.hpp against a brute-force
// scan, and two StreamPolicy objects, a master and a follower, wired by hand as the registry wires them.
#include <catch2/catch.hpp>

#include "lockstep.hpp"
#include "policy_actions.hpp"
#include "stream_policy.hpp"
#include "synopset/protocol/frame_header.hpp"

using namespace synopset;
using namespace synopset::net;
namespace p = synopset::protocol;
using synopset::net::test_support::all;
using synopset::net::test_support::frame_bytes;

namespace {

/// Master: 100 frames at steps 10 f. Follower: 60 frames at steps 15 f + 5 (it starts later, ends first).
std::int64_t master_step(std::size_t f) {
  return static_cast<std::int64_t>(10 * f);
}
std::int64_t follower_step(std::size_t f) {
  return static_cast<std::int64_t>(15 * f + 5);
}
const RunFrames kMaster{100, master_step};
const RunFrames kFollower{60, follower_step};

/// The follower's frame for a master frame, by a plain scan: its last frame whose clock value is <= the
/// master's (its first when none is).
std::int64_t scan(p::CompareClock clock, std::int64_t master_frame, const RunFrames& m, const RunFrames& f) {
  auto value = [clock](const RunFrames& r, std::size_t k) {
    if (clock == p::CompareClock::step) return static_cast<double>(r.step_of(k));
    return static_cast<double>(r.step_of(k) - r.step_of(0)) /
           static_cast<double>(r.step_of(r.frames - 1) - r.step_of(0));
  };
  const double c = value(m, static_cast<std::size_t>(master_frame));
  std::int64_t out = 0;
  for (std::size_t k = 0; k < f.frames; ++k)
    if (value(f, k) <= c) out = static_cast<std::int64_t>(k);
  return out;
}

DatasetFacts ready_facts(std::size_t frames) {
  DatasetFacts f;
  f.ready = true;
  f.frames = frames;
  return f;
}

p::CompareJoin join(int index, std::optional<p::CompareClock> clock = std::nullopt) {
  return {"cmp", {"hot", "cold"}, index, clock};
}

/// One view: a policy over its dataset with one member "c", greeted with hello.compare.
struct View {
  StreamPolicy policy;
  std::size_t frames;
  View(const std::string& dataset, std::size_t n, StreamPolicy::StepOf step_of)
      : policy({"s-" + dataset, dataset, 30.0}, std::move(step_of)), frames(n) {}
  /// Joins, ticks ready and says hello with `compare`; returns the actions of the hello.
  Actions greet(const p::CompareJoin& compare, double now) {
    policy.join("c", now);
    policy.tick(ready_facts(frames), now);
    p::Hello h{320, 200, 80, std::nullopt};
    h.compare = compare;
    return policy.message("c", h, now);
  }
};

/// Answers the Render among `actions` at once with a frame, which the member acknowledges, and so on for
/// any render that asks for; returns the view of the last one (none: nothing was rendered).
std::optional<playback::ViewState> rendered(View& v, Actions actions, double now) {
  std::optional<playback::ViewState> last;
  for (int round = 0; round < 8; ++round) {
    const auto renders = all<action::Render>(actions);
    if (renders.empty()) break;
    last = renders.back().view;
    actions = v.policy.rendered(frame_bytes(), "", now);
    for (const auto& f : all<action::SendFrame>(actions)) {
      const auto acked =
          v.policy.message(f.to, p::Ack{p::decode_header(f.frame->data(), f.frame->size())->sequence}, now);
      actions.insert(actions.end(), acked.begin(), acked.end());
    }
  }
  return last;
}

/// The `state` messages among `actions`.
std::vector<p::State> states(const Actions& actions) {
  std::vector<p::State> out;
  for (const auto& s : all<action::Send>(actions))
    if (const auto* st = std::get_if<p::State>(&s.message)) out.push_back(*st);
  return out;
}

std::shared_ptr<const MasterSnapshot> published(const Actions& actions) {
  const auto p = all<action::PublishMaster>(actions);
  return p.empty() ? nullptr : p.back().snapshot;
}

}  // namespace

TEST_CASE(
    "lockstep frames: by step the follower's last frame at or before the master's step, by fraction "
    "the same on each run's fraction played",
    "[net][lockstep]") {
  for (auto clock : {p::CompareClock::step, p::CompareClock::fraction})
    for (std::int64_t f = 0; f < 100; ++f) {
      INFO(p::compare_clock_name(clock) << " master frame " << f);
      CHECK(lockstep_frame_of(clock, f, kMaster, kFollower) == scan(clock, f, kMaster, kFollower));
    }
  // Before the follower begins it shows its first frame; once it ended first it holds its last.
  CHECK(lockstep_frame_of(p::CompareClock::step, 0, kMaster, kFollower) == 0);
  CHECK(lockstep_frame_of(p::CompareClock::step, 99, kMaster, kFollower) == 59);
  CHECK(lockstep_frame_of(p::CompareClock::step, 40, kMaster, kFollower) == 26);  // 15 * 26 + 5 = 395 <= 400
  CHECK(lockstep_frame_of(p::CompareClock::fraction, 99, kMaster, kFollower) == 59);
  // Frames beyond the master's are clamped; a run without frames maps to 0.
  CHECK(lockstep_frame_of(p::CompareClock::step, 1000, kMaster, kFollower) == 59);
  CHECK(lockstep_frame_of(p::CompareClock::step, 10, kMaster, RunFrames{0, follower_step}) == 0);
  CHECK(lockstep_frame_of(p::CompareClock::step, 10, RunFrames{0, master_step}, kFollower) == 0);
}

TEST_CASE("a follower's seek asks the master for its first frame at or after that clock value",
          "[net][lockstep]") {
  // Follower frame 20 is step 305: the master's first frame at or after it is 31 (step 310).
  CHECK(master_frame_for(p::CompareClock::step, 20, kMaster, kFollower) == 31);
  for (auto clock : {p::CompareClock::step, p::CompareClock::fraction})
    for (std::int64_t g = 0; g < 60; ++g) {
      INFO(p::compare_clock_name(clock) << " follower frame " << g);
      const auto m = master_frame_for(clock, g, kMaster, kFollower);
      // The master's frames are finer: the follower, in lockstep with that master frame, shows g again...
      CHECK(lockstep_frame_of(clock, m, kMaster, kFollower) == g);
      // ... and no earlier master frame does.
      if (m > 0 && g > 0) CHECK(lockstep_frame_of(clock, m - 1, kMaster, kFollower) < g);
    }
  // The other way round (a coarser master) the seek goes to the next frame the master's clock reaches.
  CHECK(master_frame_for(p::CompareClock::step, 33, kFollower, kMaster) ==
        22);  // step 330 -> 15 * 22 + 5 = 335
  CHECK(master_frame_for(p::CompareClock::step, 99, kFollower, kMaster) == 59);  // beyond its end: its last
}

TEST_CASE("a follower takes every field of the master's view and state but its own frame, size and extent",
          "[net][lockstep]") {
  playback::ViewState master, own;
  master.frame = 70;
  master.sub_frame = 0.5f;
  master.level = 5.5;
  master.camera.yaw = 0.3;
  master.auto_camera = false;
  master.strand_order = {2, 1};
  master.width = 640;
  own.width = 320;
  own.height = 200;
  own.jpeg_quality = 55;
  own.palette = p::ColourPalette::cvd;
  const auto v = followed_view(master, own, 12);
  CHECK(v.frame == 12);
  CHECK(v.sub_frame == 0.0f);
  CHECK(v.level == 5.5);
  CHECK(v.camera == master.camera);
  CHECK_FALSE(v.auto_camera);
  CHECK(v.strand_order == master.strand_order);
  CHECK(v.width == 320);
  CHECK(v.height == 200);
  CHECK(v.jpeg_quality == 55);
  CHECK(v.palette == p::ColourPalette::cvd);

  p::State ms, os;
  ms.playing = true;
  ms.speed = 12.0;
  ms.level = 3.0;
  ms.frames = 100;
  os.frames = 60;
  os.frames_estimated = 60;
  os.pending_seek = 4;
  const auto s = followed_state(ms, os, 9);
  CHECK(s.playing);
  CHECK(s.speed == 12.0);
  CHECK(s.level == 3.0);
  CHECK(s.frame == 9);
  CHECK(s.frames == 60);
  CHECK(s.pending_seek == 4);

  CHECK(drives_master(p::ClientMessage{p::Play{}}));
  CHECK(drives_master(p::ClientMessage{p::Seek{3}}));
  CHECK(drives_master(p::ClientMessage{p::Level{2.0, 0.0, p::Easing::linear}}));
  CHECK(drives_master(p::ClientMessage{p::Camera{}}));
  CHECK(drives_master(p::ClientMessage{p::StrandOrder{{1, 2}}}));
  CHECK_FALSE(drives_master(p::ClientMessage{p::Resize{64, 64}}));
  CHECK_FALSE(drives_master(p::ClientMessage{p::Quality{50}}));
  CHECK_FALSE(drives_master(p::ClientMessage{p::Ack{1}}));
}

TEST_CASE(
    "master and follower policies: the follower draws the master's clock in lockstep, its commands "
    "drive the master",
    "[net][lockstep][policy]") {
  View master("hot", 100, master_step), follower("cold", 60, follower_step);
  double now = 1.0;
  // The master's hello asks to join; once joined it publishes its session.
  auto a = master.greet(join(0), now);
  REQUIRE(all<action::JoinCompare>(a).size() == 1);
  CHECK(all<action::JoinCompare>(a)[0].join == join(0));
  rendered(master, a, now);
  a = master.policy.compare_joined(CompareJoined{"c", {}, false, master_step, nullptr}, now);
  rendered(master, a, now);
  auto snapshot = published(a);
  REQUIRE(snapshot);
  // The master's state names the comparison; its master frame is its own.
  REQUIRE_FALSE(states(a).empty());
  const auto ms = states(a).back();
  REQUIRE(ms.compare);
  CHECK(ms.compare->index == 0);
  CHECK(ms.compare->name == "cmp");
  CHECK(ms.compare->master_frame == ms.frame);

  // The follower joins with the master's snapshot and draws in lockstep.
  a = follower.greet(join(1), now);
  REQUIRE(all<action::JoinCompare>(a).size() == 1);
  rendered(follower, a, now);
  rendered(follower,
           follower.policy.compare_joined(CompareJoined{"c", {}, false, master_step, snapshot}, now), now);

  // The master seeks to frame 40: the follower, given the new snapshot, draws frame 26 (step 395 <= 400).
  now = 2.0;
  a = master.policy.message("c", p::Seek{40}, now);
  rendered(master, a, now);
  snapshot = published(a);
  REQUIRE(snapshot);
  a = follower.policy.master_changed(snapshot, now);
  auto v = rendered(follower, a, now);
  REQUIRE(v);
  CHECK(v->frame == 26);
  CHECK(v->step == follower_step(26));
  REQUIRE_FALSE(states(a).empty());
  for (const auto& st : states(a)) {
    REQUIRE(st.compare);
    CHECK(st.frame == 26);
    CHECK(st.step == follower_step(26));
    CHECK(st.compare->index == 1);
    CHECK(st.compare->master_frame == 40);
    CHECK(st.compare->master_step == 400);
    CHECK(st.frames == 60);
  }

  // Playing at 10 frames/s: 2 s later the master is at frame 60 and the follower, on its own timer,
  // at its frame for step 600 (39: 15 * 39 + 5 = 590).
  a = master.policy.message("c", p::Speed{10.0}, now);
  rendered(master, a, now);
  rendered(follower, follower.policy.master_changed(published(a), now), now);
  a = master.policy.message("c", p::Play{}, now);
  rendered(master, a, now);
  a = follower.policy.master_changed(published(a), now);
  rendered(follower, a, now);
  now = 4.0;
  v = rendered(follower, follower.policy.timer(now), now);
  REQUIRE(v);
  CHECK(v->frame == scan(p::CompareClock::step, 60, kMaster, kFollower));
  CHECK(v->frame == 39);
  // At the end of the master the follower holds its last frame (and stops with it).
  now = 20.0;
  v = rendered(follower, follower.policy.timer(now), now);
  REQUIRE(v);
  CHECK(v->frame == 59);

  // The follower's controller drives the master: its seek to its frame 20 (step 305) is the master's 31;
  // level and play go on unchanged; its own size stays its own.
  now = 21.0;
  a = follower.policy.message("c", p::Seek{20}, now);
  auto sent_on = all<action::ToMaster>(a);
  REQUIRE(sent_on.size() == 1);
  CHECK(sent_on[0].name == "cmp");
  CHECK(std::get<p::Seek>(sent_on[0].message).frame == 31);
  a = follower.policy.message("c", p::Level{3.0, 0.0, p::Easing::linear}, now);
  REQUIRE(all<action::ToMaster>(a).size() == 1);
  CHECK(std::holds_alternative<p::Level>(all<action::ToMaster>(a)[0].message));
  a = follower.policy.message("c", p::Resize{160, 100}, now);
  CHECK(all<action::ToMaster>(a).empty());
  rendered(follower, a, now);
  // The master applies what comes from the follower as its controller's command, and publishes.
  now = 22.0;
  a = master.policy.compare_message(p::Level{3.0, 0.0, p::Easing::linear}, now);
  rendered(master, a, now);
  snapshot = published(a);
  REQUIRE(snapshot);
  a = master.policy.compare_message(p::Seek{31}, now);
  rendered(master, a, now);
  snapshot = published(a);
  a = follower.policy.master_changed(snapshot, now);
  v = rendered(follower, a, now);
  REQUIRE(v);
  CHECK(v->frame == 20);
  CHECK(v->level == 3.0);  // shared
  CHECK(v->width == 160);  // its own size
  CHECK(v->height == 100);
}

TEST_CASE("by fraction the follower shows the same share of its run, the master's hello sets the clock",
          "[net][lockstep][policy]") {
  View master("hot", 100, master_step), follower("cold", 60, follower_step);
  double now = 1.0;
  rendered(master, master.greet(join(0, p::CompareClock::fraction), now), now);
  auto joined = master.policy.compare_joined(CompareJoined{"c", {}, false, master_step, nullptr}, now);
  auto snapshot = published(joined);
  rendered(master, joined, now);
  REQUIRE(snapshot);
  CHECK(snapshot->clock == p::CompareClock::fraction);
  // A follower's own clock field does not count: the master's does.
  rendered(follower, follower.greet(join(1, p::CompareClock::step), now), now);
  rendered(follower,
           follower.policy.compare_joined(CompareJoined{"c", {}, false, master_step, snapshot}, now), now);
  for (std::int64_t f : {33, 50, 99, 0}) {
    now += 1.0;
    auto a = master.policy.message("c", p::Seek{f}, now);
    rendered(master, a, now);
    const auto v = rendered(follower, follower.policy.master_changed(published(a), now), now);
    REQUIRE(v);
    CHECK(v->frame == scan(p::CompareClock::fraction, f, kMaster, kFollower));
  }
  // A fresh hello of the master with the step clock republishes with it.
  p::Hello h{320, 200, 80, std::nullopt};
  h.compare = join(0, p::CompareClock::step);
  snapshot = published(master.policy.message("c", h, now));
  REQUIRE(snapshot);
  CHECK(snapshot->clock == p::CompareClock::step);
}

TEST_CASE(
    "joining a comparison: a refusal reaches the member, a loading dataset is asked again, a wrong "
    "dataset is bad_compare",
    "[net][lockstep][policy]") {
  View view("cold", 60, follower_step);
  double now = 1.0;
  // View 0 of this comparison is "hot": this stream shows "cold".
  auto a = view.greet(join(0), now);
  CHECK(all<action::JoinCompare>(a).empty());
  bool refused = false;
  for (const auto& s : all<action::Send>(a))
    if (const auto* e = std::get_if<p::Error>(&s.message)) refused = e->code == "bad_compare" && s.to == "c";
  CHECK(refused);

  View other("cold", 60, follower_step);
  a = other.greet(join(1), now);
  REQUIRE(all<action::JoinCompare>(a).size() == 1);
  // Still loading: nothing now, the join again at the next tick.
  CompareJoined wait;
  wait.to = "c";
  wait.retry = true;
  CHECK(all<action::JoinCompare>(other.policy.compare_joined(wait, now)).empty());
  a = other.policy.tick(ready_facts(60), now + 0.5);
  REQUIRE(all<action::JoinCompare>(a).size() == 1);
  CHECK(all<action::JoinCompare>(a)[0].join == join(1));
  // Refused: the member hears why, and the stream stays on its own clock.
  CompareJoined no;
  no.to = "c";
  no.error = p::Error{"not_comparable", not_comparable_message("hot", 2, "cold", 3)};
  a = other.policy.compare_joined(no, now + 1.0);
  bool told = false;
  for (const auto& s : all<action::Send>(a))
    if (const auto* e = std::get_if<p::Error>(&s.message))
      told = s.to == "c" && e->code == "not_comparable" &&
             e->message.find("2 strands") != std::string::npos &&
             e->message.find("3 strands") != std::string::npos;
  CHECK(told);
  CHECK(all<action::JoinCompare>(other.policy.tick(ready_facts(60), now + 2.0)).empty());
  // Its commands are its own again.
  CHECK(all<action::ToMaster>(other.policy.message("c", p::Seek{5}, now + 2.0)).empty());
}
