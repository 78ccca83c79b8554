// StreamPolicy alone: messages and time in, actions out. No sockets, no GL, no dataset.
#include <catch2/catch.hpp>

#include "policy_actions.hpp"
#include "stream_policy.hpp"
#include "synopset/protocol/frame_header.hpp"

using namespace synopset;
using namespace synopset::net;
namespace p = synopset::protocol;
using synopset::net::test_support::all;
using synopset::net::test_support::frame_bytes;

namespace {

template <typename T>
std::vector<T> to(const Actions& actions, const std::string& member) {
  std::vector<T> out;
  for (const auto& x : all<T>(actions))
    if (x.to == member) out.push_back(x);
  return out;
}

/// The JSON messages of type M in `actions`, with their recipients.
template <typename M>
std::vector<std::pair<std::string, M>> sent(const Actions& actions) {
  std::vector<std::pair<std::string, M>> out;
  for (const auto& s : all<action::Send>(actions))
    if (const auto* m = std::get_if<M>(&s.message)) out.emplace_back(s.to, *m);
  return out;
}

std::vector<std::string> error_codes(const Actions& actions, const std::string& member) {
  std::vector<std::string> out;
  for (const auto& [who, e] : sent<p::Error>(actions))
    if (who == member || who.empty()) out.push_back(e.code);
  return out;
}

std::uint32_t sequence(const action::SendFrame& f) {
  return p::decode_header(f.frame->data(), f.frame->size())->sequence;
}

DatasetFacts ready_facts(std::size_t frames = 100, std::size_t done = 0, bool complete = false) {
  DatasetFacts f;
  f.ready = true;
  f.frames = frames;
  f.has_table = true;
  f.bonds_done = done;
  f.bonds_complete = complete;
  f.progress.stage = p::Stage::bonds;
  f.progress.done = static_cast<double>(done);
  f.progress.total = static_cast<double>(frames);
  return f;
}

/// A policy over a ready 100-frame dataset (step = 10 x frame), with the test's own clock.
struct Fixture {
  StreamPolicy policy{{"lab", "demo", 30.0}, [](std::size_t f) { return static_cast<std::int64_t>(10 * f); }};
  double now = 0.0;

  Actions at(double t, const std::function<Actions(StreamPolicy&, double)>& f) {
    now = t;
    return f(policy, now);
  }
  Actions join(const std::string& id) { return policy.join(id, now); }
  Actions msg(const std::string& id, const p::ClientMessage& m) { return policy.message(id, m, now); }
  Actions tick(const DatasetFacts& facts = ready_facts()) { return policy.tick(facts, now); }
  /// The render in flight finishes now with a good frame.
  Actions done() { return policy.rendered(frame_bytes(), "", now); }
  /// Joins, ticks the dataset ready and says hello: the first render is asked for.
  Actions greet(const std::string& id) {
    join(id);
    tick();
    return msg(id, p::Hello{320, 200, 80, std::nullopt});
  }
};

}  // namespace

TEST_CASE("the first member controls, control is taken, given and passed on when the controller leaves",
          "[net][policy]") {
  Fixture f;
  auto a = f.join("a");
  REQUIRE(sent<p::State>(a).size() == 1);
  CHECK(sent<p::State>(a)[0].second.role == p::Role::control);
  CHECK(sent<p::State>(a)[0].second.session == "lab");
  CHECK(sent<p::State>(a)[0].second.dataset == "demo");
  f.tick();
  auto b = f.join("b");
  // Everyone hears of the new member; b watches a.
  const auto states = sent<p::State>(b);
  REQUIRE(states.size() == 2);
  for (const auto& [who, s] : states) {
    CHECK(s.controller == "a");
    CHECK(s.client == who);
    CHECK(s.role == (who == "a" ? p::Role::control : p::Role::watch));
  }
  CHECK(error_codes(f.msg("b", p::Play{}), "b") == std::vector<std::string>{"not_controller"});
  // A viewer's viewport follows the controller's: not an error.
  CHECK(f.msg("b", p::Resize{640, 480}).empty());
  CHECK(f.msg("b", p::Quality{50}).empty());
  CHECK(error_codes(f.msg("b", p::GiveControl{"b"}), "b") == std::vector<std::string>{"not_controller"});
  CHECK(error_codes(f.msg("a", p::GiveControl{"nobody"}), "a") == std::vector<std::string>{"no_such_client"});
  CHECK(f.policy.controller() == "a");
  auto given = f.msg("a", p::GiveControl{"b"});
  CHECK(f.policy.controller() == "b");
  REQUIRE(sent<p::State>(given).size() == 2);
  for (const auto& [who, s] : sent<p::State>(given))
    CHECK(s.role == (who == "b" ? p::Role::control : p::Role::watch));
  CHECK(error_codes(f.msg("a", p::Seek{3}), "a") == std::vector<std::string>{"not_controller"});
  f.msg("a", p::TakeControl{});
  CHECK(f.policy.controller() == "a");
  f.join("c");
  // The controller leaves: the longest-watching member (b) controls.
  auto left = f.policy.leave("a", f.now);
  CHECK(f.policy.controller() == "b");
  REQUIRE(sent<p::State>(left).size() == 2);
  for (const auto& [who, s] : sent<p::State>(left)) CHECK(s.controller == "b");
  // A viewer leaving changes nothing for the others.
  CHECK(f.policy.leave("c", f.now).empty());
  f.policy.leave("b", f.now);
  CHECK(f.policy.controller().empty());
  CHECK(f.policy.members() == 0);
}

TEST_CASE("control messages before the dataset is ready are refused, the viewport is not", "[net][policy]") {
  Fixture f;
  f.join("a");
  DatasetFacts indexing;
  indexing.progress.stage = p::Stage::index;
  f.tick(indexing);
  CHECK(error_codes(f.msg("a", p::Seek{3}), "a") == std::vector<std::string>{"not_ready"});
  CHECK(error_codes(f.msg("a", p::Resize{640, 480}), "a").empty());
  auto hello = f.msg("a", p::Hello{320, 200, 80, std::nullopt});
  CHECK(all<action::Render>(hello).empty());  // nothing to draw yet
  CHECK(all<action::Screenshot>(f.msg("a", p::Screenshot{})).empty());
  auto ready = f.tick();
  REQUIRE(all<action::Render>(ready).size() == 1);
  CHECK(all<action::Render>(ready)[0].view.width == 320);
}

TEST_CASE("a member two frames behind gets no frames until it acks, then the latest", "[net][policy]") {
  Fixture f;
  auto first = f.greet("a");
  REQUIRE(all<action::Render>(first).size() == 1);
  auto d1 = f.at(1.0, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  REQUIRE(to<action::SendFrame>(d1, "a").size() == 1);
  CHECK(sequence(to<action::SendFrame>(d1, "a")[0]) == 1);
  f.at(2.0, [](auto& s, double t) { return s.message("a", p::Seek{5}, t); });
  auto d2 = f.at(2.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  REQUIRE(to<action::SendFrame>(d2, "a").size() == 1);
  CHECK(sequence(to<action::SendFrame>(d2, "a")[0]) == 2);
  // Two unacknowledged: a change is not even rendered.
  auto blocked = f.at(3.0, [](auto& s, double t) { return s.message("a", p::Seek{6}, t); });
  CHECK(all<action::Render>(blocked).empty());
  // An old ack frees one place: the change is rendered and sent.
  auto ack = f.at(4.0, [](auto& s, double t) { return s.message("a", p::Ack{1}, t); });
  REQUIRE(all<action::Render>(ack).size() == 1);
  CHECK(all<action::Render>(ack)[0].view.frame == 6);
  CHECK(all<action::Render>(ack)[0].view.step == 60);
  auto d3 = f.at(4.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  REQUIRE(to<action::SendFrame>(d3, "a").size() == 1);
  CHECK(sequence(to<action::SendFrame>(d3, "a")[0]) == 3);
  CHECK(all<action::SkipFrame>(d3).empty());
}

TEST_CASE("a slow member skips frames while a fast one gets every frame", "[net][policy]") {
  Fixture f;
  f.greet("fast");
  f.join("slow");
  f.msg("slow", p::Hello{320, 200, 80, std::nullopt});
  auto step = [&](double t, std::int64_t frame) {
    f.at(t, [&](auto& s, double now) { return s.message("fast", p::Seek{frame}, now); });
    return f.at(t + 0.1, [](auto& s, double now) { return s.rendered(frame_bytes(), "", now); });
  };
  auto d1 = f.at(0.5, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  CHECK(to<action::SendFrame>(d1, "slow").size() == 1);
  f.msg("fast", p::Ack{1});
  auto d2 = step(1.0, 10);
  CHECK(to<action::SendFrame>(d2, "fast").size() == 1);
  CHECK(to<action::SendFrame>(d2, "slow").size() == 1);  // its second unacknowledged
  f.msg("fast", p::Ack{2});
  for (int k = 0; k < 3; ++k) {
    auto d = step(2.0 + k, 20 + k);
    REQUIRE(to<action::SendFrame>(d, "fast").size() == 1);
    CHECK(sequence(to<action::SendFrame>(d, "fast")[0]) == static_cast<std::uint32_t>(3 + k));
    CHECK(to<action::SendFrame>(d, "slow").empty());
    CHECK(to<action::SkipFrame>(d, "slow").size() == 1);
    f.msg("fast", p::Ack{static_cast<std::uint32_t>(3 + k)});
  }
  // The slow one acks: it gets the newest frame, not the ones it missed.
  auto caught_up = f.at(6.0, [](auto& s, double t) { return s.message("slow", p::Ack{2}, t); });
  REQUIRE(to<action::SendFrame>(caught_up, "slow").size() == 1);
  CHECK(sequence(to<action::SendFrame>(caught_up, "slow")[0]) == 5);
  // Every member is sent the same buffer.
  auto d = step(7.0, 40);
  REQUIRE(all<action::SendFrame>(d).size() == 2);
  CHECK(all<action::SendFrame>(d)[0].frame == all<action::SendFrame>(d)[1].frame);
}

namespace {
/// The member each action is for, in order: "counts:a" for a `counts` Send, "frame:a", "skip:a".
std::vector<std::string> counts_and_frames(const Actions& actions) {
  std::vector<std::string> out;
  for (const auto& a : actions) {
    if (const auto* s = std::get_if<action::Send>(&a); s && std::holds_alternative<p::Counts>(s->message))
      out.push_back("counts:" + s->to);
    if (const auto* x = std::get_if<action::SendFrame>(&a)) out.push_back("frame:" + x->to);
    if (const auto* x = std::get_if<action::SkipFrame>(&a)) out.push_back("skip:" + x->to);
  }
  return out;
}
}  // namespace

TEST_CASE(
    "the counts of a rendered frame go right before it to each member that gets it, not to one that skips",
    "[net][policy]") {
  Fixture f;
  f.greet("fast");
  f.join("slow");
  f.msg("slow", p::Hello{320, 200, 80, std::nullopt});
  const p::Counts first{0, 600, 20, 140, 8};
  auto d1 = f.at(0.5, [&](auto& s, double t) { return s.rendered(frame_bytes(), "", t, first); });
  CHECK(counts_and_frames(d1) ==
        std::vector<std::string>{"counts:fast", "frame:fast", "counts:slow", "frame:slow"});
  for (const auto& [who, c] : sent<p::Counts>(d1)) CHECK(c == first);
  for (const auto& s : all<action::Send>(d1))
    if (std::holds_alternative<p::Counts>(s.message)) CHECK(s.coalesce == Coalesce::none);
  f.msg("fast", p::Ack{1});
  // slow gets its second unacknowledged frame; then it is behind and skips frame 3 and its counts.
  f.at(1.0, [](auto& s, double t) { return s.message("fast", p::Seek{10}, t); });
  const p::Counts second{10, 500, 20, 200, 48};
  auto d2 = f.at(1.1, [&](auto& s, double t) { return s.rendered(frame_bytes(), "", t, second); });
  CHECK(counts_and_frames(d2) ==
        std::vector<std::string>{"counts:fast", "frame:fast", "counts:slow", "frame:slow"});
  f.msg("fast", p::Ack{2});
  f.at(2.0, [](auto& s, double t) { return s.message("fast", p::Seek{20}, t); });
  const p::Counts third{20, 700, 20, 40, 8};
  auto d3 = f.at(2.1, [&](auto& s, double t) { return s.rendered(frame_bytes(), "", t, third); });
  CHECK(counts_and_frames(d3) == std::vector<std::string>{"counts:fast", "frame:fast", "skip:slow"});
  REQUIRE(sent<p::Counts>(d3).size() == 1);
  CHECK(sent<p::Counts>(d3)[0].second == third);
  // When slow catches up it gets the newest frame with that frame's counts, right before it.
  auto caught_up = f.at(3.0, [](auto& s, double t) { return s.message("slow", p::Ack{2}, t); });
  CHECK(counts_and_frames(caught_up) == std::vector<std::string>{"counts:slow", "frame:slow"});
  REQUIRE(sent<p::Counts>(caught_up).size() == 1);
  CHECK(sent<p::Counts>(caught_up)[0].second == third);
  // A frame without counts (none were made) sends no stale counts.
  f.msg("fast", p::Ack{3});
  f.at(4.0, [](auto& s, double t) { return s.message("fast", p::Seek{30}, t); });
  auto d4 = f.at(4.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  CHECK(to<action::SendFrame>(d4, "fast").size() == 1);
  CHECK(sent<p::Counts>(d4).empty());
}

TEST_CASE("the first image is drawn at full quality, then nothing while the view is unchanged",
          "[net][policy]") {
  Fixture f;
  auto first = f.greet("a");
  REQUIRE(all<action::Render>(first).size() == 1);
  CHECK(all<action::Render>(first)[0].quality == renderer::Quality::full);
  // Another render is never asked for while one is in flight.
  CHECK(all<action::Render>(f.msg("a", p::Seek{2})).empty());
  f.at(0.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  // The seek made during the render is drawn next.
  f.at(1.0, [](auto& s, double t) { return s.timer(t); });
  f.at(1.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  f.at(2.0, [](auto& s, double t) { return s.timer(t); });
  f.at(2.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  f.msg("a", p::Ack{3});
  for (double t : {3.0, 4.0, 5.0}) {
    auto tick = f.at(t, [](auto& s, double now) { return s.tick(ready_facts(), now); });
    CHECK(all<action::Render>(tick).empty());
    CHECK(all<action::Render>(f.policy.timer(t)).empty());
    CHECK(all<action::Render>(f.msg("a", p::Ack{3})).empty());
  }
  // A message that changes the state but not the image (follow) renders nothing either.
  auto follow = f.msg("a", p::Follow{true});
  CHECK(sent<p::State>(follow).size() == 1);
  CHECK(all<action::Render>(follow).empty());
}

TEST_CASE("a change is drawn at interactive quality, the still view is refined once at full quality",
          "[net][policy]") {
  Fixture f;
  f.greet("a");
  f.at(0.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  f.msg("a", p::Ack{1});
  auto seek = f.at(1.0, [](auto& s, double t) { return s.message("a", p::Seek{9}, t); });
  REQUIRE(all<action::Render>(seek).size() == 1);
  CHECK(all<action::Render>(seek)[0].quality == renderer::Quality::interactive);
  // Drawn quickly: the refinement waits until the view has been still for kRefineAfterS.
  auto fast = f.at(1.05, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  CHECK(all<action::Render>(fast).empty());
  REQUIRE(all<action::ArmTimer>(fast).size() == 1);
  CHECK(all<action::ArmTimer>(fast)[0].at_s == Approx(1.0 + StreamPolicy::kRefineAfterS));
  auto refine = f.at(1.0 + StreamPolicy::kRefineAfterS, [](auto& s, double t) { return s.timer(t); });
  REQUIRE(all<action::Render>(refine).size() == 1);
  CHECK(all<action::Render>(refine)[0].quality == renderer::Quality::full);
  CHECK(all<action::Render>(refine)[0].view.frame == 9);
  auto refined = f.at(1.5, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  CHECK(all<action::Render>(refined).empty());
  CHECK(all<action::ArmTimer>(refined).empty());
  CHECK(all<action::Render>(f.at(3.0, [](auto& s, double t) { return s.timer(t); })).empty());

  SECTION("while playing every image is interactive, and the end of playback is refined") {
    f.msg("a", p::Ack{3});
    f.msg("a", p::Speed{10.0});
    std::vector<renderer::Quality> qualities;
    bool in_flight = false, armed = false;
    auto collect = [&](const Actions& a) {
      for (const auto& r : all<action::Render>(a)) {
        qualities.push_back(r.quality);
        in_flight = true;
      }
      armed = armed || !all<action::ArmTimer>(a).empty();
    };
    collect(f.at(4.0, [](auto& s, double t) { return s.message("a", p::Play{}, t); }));
    std::uint32_t seq = 3;
    for (double t = 4.0; t < 30.0;) {
      t += 0.1;
      if (in_flight) {
        in_flight = false;
        collect(f.at(t, [](auto& s, double now) { return s.rendered(frame_bytes(), "", now); }));
        collect(f.msg("a", p::Ack{++seq}));
      } else if (armed) {
        armed = false;
        collect(f.at(t, [](auto& s, double now) { return s.timer(now); }));
      } else {
        break;
      }
    }
    // About 90 frames to the end at 10 frames/s, then one refinement of the last frame.
    REQUIRE(qualities.size() > 20);
    CHECK(f.now < 30.0);
    CHECK(qualities.back() == renderer::Quality::full);
    for (std::size_t k = 0; k + 1 < qualities.size(); ++k)
      CHECK(qualities[k] == renderer::Quality::interactive);
  }
}

TEST_CASE("state goes out when more than the frame changes, and every half second while playing",
          "[net][policy]") {
  Fixture f;
  f.greet("a");
  f.at(0.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  f.msg("a", p::Ack{1});
  auto play = f.at(1.0, [](auto& s, double t) { return s.message("a", p::Play{}, t); });
  const auto play_states = sent<p::State>(play);
  REQUIRE(play_states.size() == 1);
  CHECK(play_states[0].second.playing);
  for (const auto& s : all<action::Send>(play))
    if (std::holds_alternative<p::State>(s.message)) CHECK(s.coalesce == Coalesce::state);
  // At 30 frames/s for 2 s: a state about every kStateWhilePlayingS, not one per image.
  int states = 0;
  std::uint32_t seq = 1;
  for (double t = 1.05; t < 3.0; t += 0.05) {
    auto d = f.at(t, [](auto& s, double now) { return s.rendered(frame_bytes(), "", now); });
    states += static_cast<int>(sent<p::State>(d).size());
    f.msg("a", p::Ack{++seq});
    if (all<action::Render>(d).empty()) f.at(t + 0.02, [](auto& s, double now) { return s.timer(now); });
  }
  CHECK(states >= 3);
  CHECK(states <= 4);
  // A change of more than the frame goes out at once.
  auto speed = f.at(3.1, [](auto& s, double t) { return s.message("a", p::Speed{5.0}, t); });
  REQUIRE(sent<p::State>(speed).size() == 1);
  CHECK(sent<p::State>(speed)[0].second.speed == 5.0);
  CHECK(sent<p::State>(speed)[0].second.step == 10 * sent<p::State>(speed)[0].second.frame);
}

TEST_CASE("progress, synopbond and events: what goes out at each tick, and to whom", "[net][policy]") {
  Fixture f;
  f.join("a");
  f.msg("a", p::Hello{640, 200, 80, std::nullopt});
  DatasetFacts indexing;
  indexing.progress.stage = p::Stage::index;
  indexing.progress.done = 40;
  auto t0 = f.tick(indexing);
  REQUIRE(sent<p::Progress>(t0).size() == 1);
  CHECK(sent<p::Progress>(t0)[0].first.empty());  // every member
  CHECK(sent<p::Progress>(t0)[0].second.done == 40);
  CHECK(all<action::Send>(t0)[0].coalesce == Coalesce::progress);
  CHECK(all<action::SendSynopBond>(t0).empty());
  // Ready: the figure for every greeted member, the events for all, the first image.
  auto ready = f.at(0.5, [](auto& s, double t) { return s.tick(ready_facts(100, 10), t); });
  REQUIRE(all<action::SendSynopBond>(ready).size() == 1);
  CHECK(all<action::SendSynopBond>(ready)[0].to == "a");
  CHECK(all<action::SendSynopBond>(ready)[0].columns == 640);
  REQUIRE(all<action::SendEvents>(ready).size() == 1);
  CHECK(all<action::SendEvents>(ready)[0].to.empty());
  CHECK(all<action::Render>(ready).size() == 1);
  // A member greeted later gets both at once, alone.
  f.join("b");
  auto hello = f.msg("b", p::Hello{5000, 200, 80, std::nullopt});
  REQUIRE(all<action::SendSynopBond>(hello).size() == 1);
  CHECK(all<action::SendSynopBond>(hello)[0].to == "b");
  CHECK(all<action::SendSynopBond>(hello)[0].columns == StreamPolicy::kMaxColumns);
  REQUIRE(all<action::SendEvents>(hello).size() == 1);
  CHECK(all<action::SendEvents>(hello)[0].to == "b");
  // While the analysis runs: progress every tick, SynopBond refinements at most once a second,
  // events at most every two seconds, and only when the table has grown.
  int synopbond = 0, events = 0, progress = 0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.5 + 0.25 * k;
    auto tick = f.at(t, [k](auto& s, double now) { return s.tick(ready_facts(100, 10 + k), now); });
    synopbond += static_cast<int>(all<action::SendSynopBond>(tick).size());
    events += static_cast<int>(all<action::SendEvents>(tick).size());
    progress += static_cast<int>(sent<p::Progress>(tick).size());
  }
  CHECK(progress == 20);
  CHECK(synopbond == 2 * 5);  // two members, at 1.5, 2.5, 3.5, 4.5, 5.5 s
  CHECK(events == 2);         // at 2.5 and 4.5 s
  // Complete: the last refinement and events at once, then silence.
  auto complete = f.at(5.6, [](auto& s, double t) { return s.tick(ready_facts(100, 100, true), t); });
  CHECK(all<action::SendSynopBond>(complete).size() == 2);
  CHECK(all<action::SendEvents>(complete).size() == 1);
  CHECK(sent<p::Progress>(complete).size() == 1);
  auto after = f.at(5.7, [](auto& s, double t) { return s.tick(ready_facts(100, 100, true), t); });
  CHECK(after.empty());
}

TEST_CASE("a dataset failure is reported once, whatever the renders do", "[net][policy]") {
  Fixture f;
  f.greet("a");
  DatasetFacts failed = ready_facts();
  failed.failed = true;
  failed.error = "trajectory.dat:12: bad line";

  SECTION("before any render failure, and not again after a good frame") {
    auto t1 = f.tick(failed);
    REQUIRE(sent<p::Error>(t1).size() == 1);
    CHECK(sent<p::Error>(t1)[0].second.code == "dataset_failed");
    CHECK(sent<p::Error>(t1)[0].second.message == failed.error);
    CHECK(sent<p::Error>(t1)[0].first.empty());
    CHECK(sent<p::Error>(f.tick(failed)).empty());
    f.at(0.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
    CHECK(sent<p::Error>(f.at(1.0, [&](auto& s, double t) { return s.tick(failed, t); })).empty());
  }
  SECTION("after a render failure") {
    auto bad = f.at(0.1, [](auto& s, double t) { return s.rendered(nullptr, "out of memory", t); });
    REQUIRE(sent<p::Error>(bad).size() == 1);
    CHECK(sent<p::Error>(bad)[0].second.code == "render_failed");
    auto t1 = f.tick(failed);
    REQUIRE(sent<p::Error>(t1).size() == 1);
    CHECK(sent<p::Error>(t1)[0].second.code == "dataset_failed");
  }
}

TEST_CASE("a render failure is reported once and not retried until the view changes", "[net][policy]") {
  Fixture f;
  f.greet("a");
  auto bad = f.at(0.1, [](auto& s, double t) { return s.rendered(nullptr, "renderer unavailable", t); });
  CHECK(error_codes(bad, "a") == std::vector<std::string>{"render_failed"});
  CHECK(all<action::Render>(bad).empty());
  CHECK(all<action::Render>(f.at(1.0, [](auto& s, double t) { return s.timer(t); })).empty());
  auto seek = f.at(2.0, [](auto& s, double t) { return s.message("a", p::Seek{4}, t); });
  REQUIRE(all<action::Render>(seek).size() == 1);
  CHECK(sent<p::Error>(f.at(2.1, [](auto& s, double t) { return s.rendered(nullptr, "again", t); })).empty());
  f.at(3.0, [](auto& s, double t) { return s.message("a", p::Seek{5}, t); });
  f.at(3.1, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  f.at(4.0, [](auto& s, double t) { return s.message("a", p::Seek{6}, t); });
  // After a good frame a new failure is news again.
  CHECK(error_codes(f.at(4.1, [](auto& s, double t) { return s.rendered(nullptr, "lost", t); }), "a") ==
        std::vector<std::string>{"render_failed"});
}

TEST_CASE("a screenshot is the current view at the asked size, for the asking member alone",
          "[net][policy]") {
  Fixture f;
  f.greet("a");
  f.join("b");
  f.msg("a", p::Seek{12});
  auto shot = f.msg("b", p::Screenshot{p::ImageFormat::jpeg, 800, 600});
  REQUIRE(all<action::Screenshot>(shot).size() == 1);
  const auto s = all<action::Screenshot>(shot)[0];
  CHECK(s.to == "b");
  CHECK(s.format == p::ImageFormat::jpeg);
  CHECK(s.view.frame == 12);
  CHECK(s.view.step == 120);
  CHECK(s.view.width == 800);
  CHECK(s.view.height == 600);
  const auto same = all<action::Screenshot>(f.msg("a", p::Screenshot{p::ImageFormat::png, 0, 0}))[0];
  CHECK(same.view.width == 320);
  CHECK(same.view.height == 200);
}

TEST_CASE("the palette message follows hello: to the member, to everyone when the controller changes it",
          "[policy][palette]") {
  StreamPolicy policy{{"lab", "demo", 30.0, synopset::renderer::Palette::cvd},
                      [](std::size_t f) { return static_cast<std::int64_t>(f); }};
  const auto palettes = [](const Actions& actions) {
    std::vector<std::pair<std::string, p::ColourPalette>> out;
    for (const auto& a : actions)
      if (const auto* s = std::get_if<action::Send>(&a))
        if (const auto* m = std::get_if<p::Palette>(&s->message)) out.emplace_back(s->to, m->name);
    return out;
  };
  policy.join("a", 0.0);
  policy.join("b", 0.0);
  // No palette in the hello: the server's default (cvd here), to that member only.
  auto got = palettes(policy.message("b", p::Hello{320, 200, 80, std::nullopt}, 0.1));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == std::make_pair(std::string("b"), p::ColourPalette::cvd));
  // The controller asks for the default palette: everyone learns the change.
  got = palettes(policy.message("a", p::Hello{320, 200, 80, p::ColourPalette::standard}, 0.2));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == std::make_pair(std::string(), p::ColourPalette::standard));
  // A watcher's hello does not change the session's palette; it learns the current one.
  got = palettes(policy.message("b", p::Hello{320, 200, 80, p::ColourPalette::cvd}, 0.3));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == std::make_pair(std::string("b"), p::ColourPalette::standard));
}

TEST_CASE(
    "the controller's later hello changes the palette mid-session: everyone hears it, the view is redrawn in "
    "it",
    "[policy][palette]") {
  Fixture f;
  f.greet("a");
  f.join("b");
  f.msg("b", p::Hello{320, 200, 80, std::nullopt});
  f.at(1.0, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  f.at(1.1, [](auto& s, double t) { return s.message("a", p::Ack{1}, t); });
  f.at(1.1, [](auto& s, double t) { return s.message("b", p::Ack{1}, t); });
  // The page's palette toggle: the controller says hello again, with the same viewport.
  auto changed = f.at(2.0, [](auto& s, double t) {
    return s.message("a", p::Hello{320, 200, 80, p::ColourPalette::cvd}, t);
  });
  const auto palettes = sent<p::Palette>(changed);
  REQUIRE(palettes.size() == 1);
  CHECK(palettes[0].first.empty());  // to everyone
  CHECK(palettes[0].second.name == p::ColourPalette::cvd);
  REQUIRE(all<action::Render>(changed).size() == 1);
  REQUIRE(all<action::Render>(changed)[0].view.palette.has_value());
  CHECK(*all<action::Render>(changed)[0].view.palette == p::ColourPalette::cvd);
  CHECK(all<action::Render>(changed)[0].view.width == 320);
  f.at(2.5, [](auto& s, double t) { return s.rendered(frame_bytes(), "", t); });
  // A watcher's toggle changes nothing shared: the palette stays cvd (told to it alone).
  auto watcher = f.at(3.0, [](auto& s, double t) {
    return s.message("b", p::Hello{320, 200, 80, p::ColourPalette::standard}, t);
  });
  for (const auto& r : all<action::Render>(watcher))  // at most the still view's refinement, still in cvd
    CHECK(r.view.palette == std::optional<p::ColourPalette>(p::ColourPalette::cvd));
  REQUIRE(sent<p::Palette>(watcher).size() == 1);
  CHECK(sent<p::Palette>(watcher)[0].first == "b");
  CHECK(sent<p::Palette>(watcher)[0].second.name == p::ColourPalette::cvd);
}

TEST_CASE("while the index is built, state says so and a seek beyond the indexed frames waits for its frame",
          "[net][policy][indexing]") {
  Fixture f;
  f.join("a");
  DatasetFacts indexing = ready_facts(100);
  indexing.frames_expected = 10000;
  f.tick(indexing);
  f.msg("a", p::Hello{320, 200, 80, std::nullopt});
  // Each image drawn is acknowledged at once (a fast client).
  auto draw = [&f] {
    for (const auto& fr : all<action::SendFrame>(f.done())) f.msg(fr.to, p::Ack{sequence(fr)});
  };
  draw();
  f.now = 1.0;
  auto seek = f.msg("a", p::Seek{5000});
  CHECK(error_codes(seek, "a").empty());
  auto states = sent<p::State>(seek);
  REQUIRE(states.size() == 1);
  CHECK(states[0].second.indexing);
  CHECK(states[0].second.frames == 100);
  CHECK(states[0].second.frames_estimated == 10000);
  CHECK(states[0].second.pending_seek == 5000);
  CHECK(states[0].second.frame == 99);
  draw();  // whatever the seek drew
  // The index reaches frame 5000: the view goes there and the wait ends.
  f.now = 2.0;
  indexing.frames = 6000;
  auto reached = f.tick(indexing);
  states = sent<p::State>(reached);
  REQUIRE_FALSE(states.empty());
  CHECK(states.back().second.frame == 5000);
  CHECK_FALSE(states.back().second.pending_seek);
  REQUIRE(all<action::Render>(reached).size() == 1);
  CHECK(all<action::Render>(reached)[0].view.frame == 5000);
  // Indexing done: the estimate gives way to the count.
  draw();
  f.now = 3.0;
  auto finished = f.tick(ready_facts(8000));
  states = sent<p::State>(finished);
  REQUIRE_FALSE(states.empty());
  CHECK_FALSE(states.back().second.indexing);
  CHECK(states.back().second.frames_estimated == 8000);
}

TEST_CASE("pick asks for the scene of the image the member means: its last one, or one it names",
          "[net][policy][pick]") {
  Fixture f;
  f.greet("a");
  f.join("b");
  f.msg("b", p::Hello{320, 200, 80, std::nullopt});
  // Nothing sent yet: nothing to pick.
  CHECK(error_codes(f.msg("a", p::Pick{10, 20, std::nullopt}), "a") == std::vector<std::string>{"no_image"});
  auto first = std::make_shared<const renderer::Scene>();
  f.at(1.0, [&](auto& s, double t) { return s.rendered(frame_bytes(), "", t, std::nullopt, first); });
  auto picked = f.msg("a", p::Pick{10, 20, std::nullopt});
  REQUIRE(all<action::Pick>(picked).size() == 1);
  const auto job = all<action::Pick>(picked)[0];
  CHECK(job.to == "a");
  CHECK(job.seq == 1);
  CHECK(job.frame == 0);
  CHECK(job.step == 0);
  CHECK(job.scene == first);
  CHECK(job.pick.x == 10);
  // A member that watches may pick too: it changes nothing.
  auto watcher = f.msg("b", p::Pick{5, 6, 1u});
  REQUIRE(to<action::Pick>(watcher, "b").size() == 1);
  CHECK(error_codes(watcher, "b").empty());
  // An image never sent is refused.
  CHECK(error_codes(f.msg("a", p::Pick{1, 1, 7u}), "a") == std::vector<std::string>{"no_image"});
}

TEST_CASE("pick keeps the scenes of the newest images only, each with the frame it shows",
          "[net][policy][pick]") {
  Fixture f;
  // The frame of the render in flight, from the last Render action seen.
  std::int64_t rendering = -1;
  auto note = [&](const Actions& a) {
    if (!all<action::Render>(a).empty()) rendering = all<action::Render>(a).back().view.frame;
    return a;
  };
  note(f.greet("a"));
  std::vector<std::shared_ptr<const renderer::Scene>> scenes;
  std::vector<std::int64_t> frames;
  const std::size_t n = StreamPolicy::kPickableImages + 2;
  for (std::size_t k = 0; k < n; ++k) {
    scenes.push_back(std::make_shared<const renderer::Scene>());
    frames.push_back(rendering);
    const double t = 1.0 + double(k);
    note(f.at(t, [&](auto& s, double now) {
      return s.rendered(frame_bytes(), "", now, std::nullopt, scenes.back());
    }));
    note(f.msg("a", p::Ack{static_cast<std::uint32_t>(k + 1)}));
    note(f.at(t + 0.5,
              [&](auto& s, double now) { return s.message("a", p::Seek{std::int64_t(10 * (k + 1))}, now); }));
  }
  REQUIRE(frames.front() == 0);
  for (std::uint32_t seq = 1; seq <= n; ++seq) {
    INFO("seq " << seq);
    const auto a = f.msg("a", p::Pick{0, 0, seq});
    if (seq <= n - StreamPolicy::kPickableImages) {
      CHECK(error_codes(a, "a") == std::vector<std::string>{"no_image"});
      continue;
    }
    REQUIRE(all<action::Pick>(a).size() == 1);
    const auto job = all<action::Pick>(a)[0];
    CHECK(job.scene == scenes[seq - 1]);
    CHECK(job.frame == frames[seq - 1]);
    CHECK(job.step == 10 * frames[seq - 1]);
    f.policy.pick_done("a");
  }
}

TEST_CASE("one pick per member is in flight: one that comes meanwhile waits, replaced by a newer one",
          "[net][policy][pick]") {
  Fixture f;
  f.greet("a");
  f.at(1.0, [&](auto& s, double t) {
    return s.rendered(frame_bytes(), "", t, std::nullopt, std::make_shared<const renderer::Scene>());
  });
  REQUIRE(all<action::Pick>(f.msg("a", p::Pick{1, 1, std::nullopt})).size() == 1);
  CHECK(all<action::Pick>(f.msg("a", p::Pick{2, 2, std::nullopt})).empty());
  CHECK(all<action::Pick>(f.msg("a", p::Pick{3, 3, std::nullopt})).empty());
  const auto next = f.policy.pick_done("a");
  REQUIRE(all<action::Pick>(next).size() == 1);
  CHECK(all<action::Pick>(next)[0].pick.x == 3);
  CHECK(all<action::Pick>(f.policy.pick_done("a")).empty());
  CHECK(all<action::Pick>(f.msg("a", p::Pick{4, 4, std::nullopt})).size() == 1);
  CHECK(f.policy.pick_done("nobody").empty());
}

TEST_CASE(
    "select and filter: only the controller changes them and each change is drawn and sent to every member",
    "[net][policy][select]") {
  Fixture f;
  DatasetFacts facts = ready_facts();
  // Strand 1 = [0, 10), strand 2 = [10, 30).
  facts.strands =
      std::make_shared<const playback::StrandMap>(playback::StrandMap{30, {{{0, 10}}, {{10, 30}}}});
  f.join("a");
  f.tick(facts);
  f.msg("a", p::Hello{320, 200, 80, std::nullopt});
  f.join("b");
  f.msg("b", p::Hello{320, 200, 80, std::nullopt});
  f.done();
  f.now = 1.0;
  // A watcher gets the refusal of every control message, and nothing changes.
  for (const p::ClientMessage& m :
       {p::ClientMessage{p::Select{{1}, {}, p::SelectMode::set}}, p::ClientMessage{p::Filter{{"correct"}}}}) {
    const auto refused = f.msg("b", m);
    CHECK(error_codes(refused, "b") == std::vector<std::string>{"not_controller"});
    CHECK(sent<p::State>(refused).empty());
    CHECK(all<action::Render>(refused).empty());
  }
  const auto selected = f.msg("a", p::Select{{2}, {}, p::SelectMode::set});
  const auto states = sent<p::State>(selected);
  REQUIRE(states.size() == 2);
  for (const auto& [who, s] : states) {
    INFO(who);
    CHECK(s.selection.count == 20);
    CHECK(s.selection.strands == std::vector<int>{2});
    CHECK(s.selection.nucleotides == std::vector<p::NucleotideRange>{{10, 30}});
  }
  // The image changes: a render of the selection.
  const auto renders = all<action::Render>(selected);
  REQUIRE(renders.size() == 1);
  CHECK(renders[0].view.selection == std::vector<p::NucleotideRange>{{10, 30}});
  // Drawn and acknowledged, then refined at full quality and acknowledged: the stream is still.
  f.now = 2.0;
  f.done();
  f.msg("a", p::Ack{2});
  f.msg("b", p::Ack{2});
  f.now = 2.5;
  f.done();
  f.msg("a", p::Ack{3});
  f.msg("b", p::Ack{3});
  f.now = 3.0;
  const auto filtered = f.msg("a", p::Filter{{"incorrect"}});
  REQUIRE(sent<p::State>(filtered).size() == 2);
  for (const auto& [who, s] : sent<p::State>(filtered))
    CHECK(s.filter == std::vector<std::string>{"incorrect"});
  REQUIRE(all<action::Render>(filtered).size() == 1);
  CHECK(all<action::Render>(filtered)[0].view.filter == std::vector<std::string>{"incorrect"});
  CHECK(all<action::Render>(filtered)[0].view.selection == std::vector<p::NucleotideRange>{{10, 30}});
  // A strand the dataset does not have: the sender alone hears why; no state, no image.
  const auto bad = f.msg("a", p::Select{{3}, {}, p::SelectMode::add});
  CHECK(error_codes(bad, "a") == std::vector<std::string>{"bad_selection"});
  CHECK(sent<p::State>(bad).empty());
  CHECK(all<action::Render>(bad).empty());
}
