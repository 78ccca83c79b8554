// Comparison sessions over real WebSockets (issue 25 item 2): two demo runs in lockstep, each view on its
// own socket and stream joined by hello.compare, show the frames the comparison clock says; the
// follower's commands drive the master; runs that cannot be compared are refused. Deadlines are generous;
// nothing is timed.
#include <catch2/catch.hpp>

#include "synopset/analysis/comparison.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/server.hpp"
#include "temp_dir.hpp"
#include "ws_client.hpp"

using namespace synopset;
using namespace synopset::testing;
using namespace std::chrono_literals;
namespace p = synopset::protocol;

namespace {
constexpr auto kDeadline = 60s;

/// Demo runs of different lengths and step spacings, served on a free loopback port.
struct Runs {
  TempDir tmp;
  net::DatasetRegistry registry;
  std::unique_ptr<net::RenderService> render;
  std::unique_ptr<net::Server> server;

  void add(const std::string& id, demo::Kind kind, std::uint64_t seed, std::size_t frames,
           std::uint64_t first_step, std::uint64_t step_interval, std::size_t nucleotides = 96) {
    demo::DemoOptions o;
    o.nucleotides = nucleotides;
    o.frames = frames;
    o.kind = kind;
    o.seed = seed;
    o.first_step = first_step;
    o.step_interval = step_interval;
    demo::write_demo(tmp.path() / id, o);
    net::DatasetOptions d;
    d.cache_dir = tmp.path() / ("cache-" + id);
    registry.add(std::make_shared<net::Dataset>(net::discover_dataset(tmp.path() / id), d));
  }
  void start() {
    registry.start_all();
    for (const auto& d : registry.all()) REQUIRE(d->wait_ready(120s));
    render = std::make_unique<net::RenderService>();
    net::ServerConfig config;
    config.port = 0;
    server = std::make_unique<net::Server>(config, registry, *render);
    server->start();
  }
  /// View `index` of comparison `name` of `ids`: its own socket and session, hello with compare.
  std::unique_ptr<WsClient> view(const std::string& name, const std::vector<std::string>& ids, int index,
                                 std::optional<p::CompareClock> clock = std::nullopt) {
    auto c =
        std::make_unique<WsClient>(server->port(), "/ws?dataset=" + ids[static_cast<std::size_t>(index)] +
                                                       "&session=" + name + "-" + std::to_string(index));
    p::Hello h{160, 100, 70, std::nullopt};
    h.compare = p::CompareJoin{name, ids, index, clock};
    c->send(h);
    return c;
  }
  /// The master (view 0, with `clock`) and the follower (view 1) of comparison `name`, each past its
  /// first frame.
  std::pair<std::unique_ptr<WsClient>, std::unique_ptr<WsClient>> pair(
      const std::string& name, const std::vector<std::string>& ids,
      std::optional<p::CompareClock> clock = std::nullopt) {
    auto master = view(name, ids, 0, clock);
    auto follower = view(name, ids, 1);
    REQUIRE(master->next_frame(kDeadline));
    REQUIRE(follower->next_frame(kDeadline));
    return {std::move(master), std::move(follower)};
  }
  /// The frame of run `follower` in lockstep with frame `master_frame` of run `master` (analysis's own
  /// function on the datasets' steps).
  std::int64_t lockstep(const std::string& master, std::int64_t master_frame, const std::string& follower,
                        analysis::CompareClock clock) const {
    const auto m = registry.find(master), f = registry.find(follower);
    const double value = analysis::clock_value(clock, m->step(static_cast<std::size_t>(master_frame)),
                                               m->step(0), m->step(m->frame_count() - 1));
    return static_cast<std::int64_t>(
        analysis::lockstep_frame(clock, value, f->frame_count(), [&](std::size_t k) { return f->step(k); }));
  }
};

/// Reads frames (acknowledging them) until one shows `frame`; its header.
std::optional<p::FrameHeader> frame_showing(WsClient& c, std::int64_t frame) {
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < end) {
    auto h = c.next_frame(kDeadline);
    if (!h) return std::nullopt;
    if (h->frame == frame) return h;
  }
  return std::nullopt;
}

/// The `state` with a comparison whose master frame is `master_frame` (not playing): the last one read
/// (it comes before the frame it goes with), else the next.
std::optional<p::State> state_at(WsClient& c, std::int64_t master_frame) {
  const auto at = [&](const p::State& st) {
    return st.compare && st.compare->master_frame == master_frame && !st.playing;
  };
  if (c.last_state && at(*c.last_state)) return c.last_state;
  auto r = c.read_until(
      [&](const Received& m) {
        auto s = m.message();
        if (!s || !std::holds_alternative<p::State>(*s)) {
          if (auto h = m.header(); h && h->kind == p::FrameKind::stream_jpeg) c.send(p::Ack{h->sequence});
          return false;
        }
        return at(std::get<p::State>(*s));
      },
      kDeadline);
  if (!r) return std::nullopt;
  return std::get<p::State>(*r->message());
}

/// The master seeks to `target`: it shows that frame, and the follower its frame in lockstep with it, in its
/// frame header and its `state` (returned).
p::State seek_in_lockstep(const Runs& runs, WsClient& master, WsClient& follower,
                          const std::vector<std::string>& ids, std::int64_t target,
                          analysis::CompareClock clock) {
  master.send(p::Seek{target});
  const auto expected = runs.lockstep(ids[0], target, ids[1], clock);
  REQUIRE(frame_showing(master, target));
  const auto shown = frame_showing(follower, expected);
  REQUIRE(shown);
  CHECK(shown->step == runs.registry.find(ids[1])->step(static_cast<std::size_t>(expected)));
  const auto s = state_at(follower, target);
  REQUIRE(s);
  CHECK(s->frame == expected);
  return *s;
}

}  // namespace

TEST_CASE("two assembly runs in lockstep by step: the follower shows its frame at the master's step",
          "[net][session][gl][compare]") {
  Runs runs;
  // A: 120 frames at steps 1000, 2000, ..., 120000; B: 40 frames from step 1500 every 2000, to 79500 (it
  // ends first).
  runs.add("a", demo::Kind::kAssembly, 1, 120, 1000, 1000);
  runs.add("b", demo::Kind::kAssembly, 2, 40, 1500, 2000);
  runs.start();
  const std::vector<std::string> ids{"a", "b"};
  auto [master, follower] = runs.pair("lock", ids);

  for (std::int64_t target : {60, 0, 119, 33}) {
    INFO("master frame " << target);
    const auto s = seek_in_lockstep(runs, *master, *follower, ids, target, analysis::CompareClock::step);
    CHECK(s.compare->index == 1);
    CHECK(s.compare->name == "lock");
    CHECK(s.compare->master_step == runs.registry.find("a")->step(static_cast<std::size_t>(target)));
  }
  // The master ends after the follower: at its last frame the follower holds its own last frame.
  CHECK(runs.lockstep("a", 119, "b", analysis::CompareClock::step) == 39);

  // The follower's controller drives the comparison: its seek to its frame 20 moves the master to its first
  // frame at or after that step, and the level it sets shows in both views.
  follower->send(p::Seek{20});
  const auto b20 = runs.registry.find("b")->step(20);
  const auto master_frame = (b20 - 1000 + 999) / 1000;  // A's first frame with step >= b20
  REQUIRE(frame_showing(*master, master_frame));
  REQUIRE(frame_showing(*follower, 20));
  follower->send(p::Level{2.0, 0.0, p::Easing::linear});
  for (auto* c : {master.get(), follower.get()}) {
    std::optional<p::FrameHeader> h;
    do h = c->next_frame(kDeadline);
    while (h && h->level_milli != 2000);
    REQUIRE(h);
  }

  // Playing from the master: every state the follower is sent while playing has its frame in lockstep
  // with the master frame it names.
  master->send(p::Seek{0});
  master->send(p::Speed{20.0});
  master->send(p::Play{});
  int checked = 0;
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (checked < 5 && std::chrono::steady_clock::now() < end) {
    auto r = follower->read(2s);
    if (!r) continue;
    if (auto h = r->header()) {
      follower->send(p::Ack{h->sequence});
      continue;
    }
    auto m = r->message();
    if (!m || !std::holds_alternative<p::State>(*m)) continue;
    const auto& s = std::get<p::State>(*m);
    REQUIRE(s.compare);
    if (!s.playing) continue;
    CHECK(s.frame == runs.lockstep("a", s.compare->master_frame, "b", analysis::CompareClock::step));
    ++checked;
  }
  CHECK(checked >= 3);
  master->send(p::Pause{});
}

TEST_CASE(
    "an assembly against a disassembly in lockstep by fraction; runs of other strand counts are "
    "refused",
    "[net][session][gl][compare]") {
  Runs runs;
  runs.add("up", demo::Kind::kAssembly, 3, 100, 1000, 1000);
  runs.add("down", demo::Kind::kDisassembly, 4, 64, 0, 5000);
  runs.add("large", demo::Kind::kAssembly, 1, 12, 1000, 1000, 400);
  runs.start();
  const std::vector<std::string> ids{"up", "down"};
  auto [master, follower] = runs.pair("frac", ids, p::CompareClock::fraction);
  for (std::int64_t target : {50, 99, 25, 0}) {
    INFO("master frame " << target);
    const auto s = seek_in_lockstep(runs, *master, *follower, ids, target, analysis::CompareClock::fraction);
    CHECK(s.compare->clock == p::CompareClock::fraction);
  }
  CHECK(runs.lockstep("up", 99, "down", analysis::CompareClock::fraction) == 63);  // both end together

  const auto strands = [&](const std::string& id) { return runs.registry.find(id)->strand_lengths().size(); };
  REQUIRE(strands("up") != strands("large"));
  auto refused = runs.view("bad", {"up", "large"}, 1);
  const auto e = refused->next<p::Error>(kDeadline);
  REQUIRE(e);
  CHECK(e->code == "not_comparable");
  CHECK(e->message.find(std::to_string(strands("up")) + " strands") != std::string::npos);
  CHECK(e->message.find(std::to_string(strands("large")) + " strands") != std::string::npos);
  auto unknown = runs.view("bad2", {"up", "nowhere"}, 0);
  const auto e2 = unknown->next<p::Error>(kDeadline);
  REQUIRE(e2);
  CHECK(e2->code == "not_found");
}
