// Sessions over a loopback port with the real renderer (llvmpipe): deadlines are generous (>= 30 s),
// nothing here asserts a speed.
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server_fixture.hpp"
#include "synopset/renderer/image.hpp"

using namespace synopset;
using namespace synopset::testing;
using namespace std::chrono_literals;
namespace p = synopset::protocol;

namespace {
constexpr auto kDeadline = 60s;

bool is_jpeg(const std::vector<std::uint8_t>& b) {
  return b.size() > 4 && b[0] == 0xFF && b[1] == 0xD8;
}

/// The status counts of `frame` from the statuses REST's frames/{n}/bonds lists.
p::Counts rest_counts(const ServerFixture& f, std::int64_t frame) {
  const auto r =
      http_get(f.port(), "/api/datasets/" + f.dataset->id() + "/frames/" + std::to_string(frame) + "/bonds");
  REQUIRE(r.status == 200);
  p::Counts c;
  c.frame = frame;
  const auto body = nlohmann::json::parse(r.body);
  for (const auto& s : body.at("status")) {
    const std::string name = s.get<std::string>();
    if (name == "correct") ++c.correct;
    if (name == "single") ++c.single;
    if (name == "unbonded") ++c.unbonded;
    if (name == "incorrect" || name == "single_bonded") ++c.incorrect;
  }
  return c;
}

/// The next `counts` message, and that the very next message is the stream frame of the same frame
/// (acknowledged). Returns the counts and the frame's header.
std::pair<p::Counts, p::FrameHeader> counts_then_frame(WsClient& c) {
  auto counts = c.next<p::Counts>(kDeadline);
  REQUIRE(counts);
  auto next = c.read(kDeadline);
  REQUIRE(next);
  const auto h = next->header();
  REQUIRE(h);
  CHECK(h->kind == p::FrameKind::stream_jpeg);
  CHECK(static_cast<std::int64_t>(h->frame) == counts->frame);
  c.send(p::Ack{h->sequence});
  return {*counts, *h};
}
}  // namespace

TEST_CASE("hello gives a state and a first JPEG frame with a valid header", "[net][session][gl]") {
  ServerFixture f;
  auto c = f.connect();
  auto state = c->next<p::State>(kDeadline);
  REQUIRE(state);
  CHECK(state->role == p::Role::control);
  CHECK(state->dataset == f.dataset->id());
  auto h = c->next_frame(kDeadline);
  REQUIRE(h);
  CHECK(h->frame == 0);
  CHECK(h->width == 320);
  CHECK(h->height == 200);
  CHECK(h->level_milli == 1000);
  CHECK(h->payload_length == c->last_payload.size());
  CHECK(is_jpeg(c->last_payload));
  // Nothing changed: no second frame arrives.
  CHECK_FALSE(c->next_frame(2s));
}

TEST_CASE("each stream frame comes right after the counts of its frame, which agree with REST's statuses",
          "[net][session][gl]") {
  ServerFixture f;
  REQUIRE(f.dataset->wait_ready(kDeadline));  // topology() is valid once ready
  const auto nucleotides = static_cast<std::int64_t>(f.dataset->topology().size());
  auto c = f.connect();
  for (std::int64_t frame : {0, 150, 399}) {
    INFO("frame " << frame);
    if (frame > 0) c->send(p::Seek{frame});
    p::Counts counts;
    p::FrameHeader h;
    do std::tie(counts, h) = counts_then_frame(*c);
    while (static_cast<std::int64_t>(h.frame) != frame);
    CHECK(counts.correct + counts.single + counts.unbonded + counts.incorrect == nucleotides);
    const auto rest = rest_counts(f, frame);
    INFO("stream " << p::to_json(p::ServerMessage{counts}) << ", REST "
                   << p::to_json(p::ServerMessage{rest}));
    CHECK(counts == rest);
  }
}

TEST_CASE("play advances the frame index, speed changes the rate, seek and level change the image",
          "[net][session][gl]") {
  ServerFixture f(400);
  auto c = f.connect();
  REQUIRE(c->next_frame(kDeadline));
  c->send(p::Speed{0.1});
  c->send(p::Play{});
  // At 0.1 frames/s the index stays at 0 for the first seconds.
  auto slow = c->next<p::State>(kDeadline);
  REQUIRE(slow);
  std::this_thread::sleep_for(1s);
  c->send(p::Speed{1e4});
  // At 10^4 frames/s playback reaches the last frame and stops there.
  std::optional<p::FrameHeader> h;
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  std::uint32_t highest = 0;
  while (std::chrono::steady_clock::now() < end && highest < 399) {
    h = c->next_frame(kDeadline);
    REQUIRE(h);
    highest = std::max(highest, h->frame);
  }
  CHECK(highest == 399);
  // (A still view is refined once at full quality: a frame of the old view may come first.)
  c->send(p::Seek{7});
  do h = c->next_frame(kDeadline);
  while (h && h->frame != 7);
  REQUIRE(h);
  c->send(p::Level{3.0, 0.0, p::Easing::linear});
  do h = c->next_frame(kDeadline);
  while (h && h->level_milli != 3000);
  REQUIRE(h);
  CHECK(h->frame == 7);
}

TEST_CASE("bad messages get an error and the session keeps working", "[net][session][gl]") {
  ServerFixture f;
  auto c = f.connect();
  REQUIRE(c->next_frame(kDeadline));
  c->send_text("{not json");
  auto e1 = c->next<p::Error>(kDeadline);
  REQUIRE(e1);
  CHECK(e1->code == "bad_json");
  c->send_text(R"({"type":"teleport"})");
  auto e2 = c->next<p::Error>(kDeadline);
  REQUIRE(e2);
  CHECK(e2->code == "unknown_type");
  c->send_text(R"({"type":"seek","frame":"three"})");
  auto e3 = c->next<p::Error>(kDeadline);
  REQUIRE(e3);
  CHECK(e3->code == "bad_message");
  c->send(p::Seek{5});
  auto h = c->next_frame(kDeadline);
  REQUIRE(h);
  CHECK(h->frame == 5);
}

TEST_CASE("a 100 MB message closes that connection cleanly, the server still serves", "[net][session][gl]") {
  ServerFixture f;
  {
    auto c = f.connect();
    REQUIRE(c->next_frame(kDeadline));
    std::string huge(100u << 20, ' ');
    huge[0] = '{';
    try {
      c->send_text(huge);
    } catch (const std::exception&) {
      // The server may close while we are still writing: that is the clean refusal too.
    }
    CHECK_FALSE(c->read_until([](const Received&) { return false; }, kDeadline));
  }
  auto health = http_get(f.port(), "/api/health");
  CHECK(health.status == 200);
  auto c2 = f.connect();
  CHECK(c2->next_frame(kDeadline));
}

TEST_CASE("20 concurrent clients each get frames", "[net][session][gl]") {
  ServerFixture f;
  std::vector<std::unique_ptr<WsClient>> clients;
  for (int i = 0; i < 20; ++i) clients.push_back(f.connect("", 160, 100));
  for (auto& c : clients) REQUIRE(c->next_frame(kDeadline));
  for (auto& c : clients) c->send(p::Seek{3});
  for (auto& c : clients) {
    auto h = c->next_frame(kDeadline);
    REQUIRE(h);
    CHECK(h->frame == 3);
  }
}

namespace {
// The controller plays fast in a shared session whose other member never reads nor acks; the
// controller and a private session elsewhere must keep getting frames. The stalled member connects
// only once the controller has joined: otherwise it may join first and hold control (the controller's
// play is then refused, as seen in CI).
void check_stalled_member_does_not_stall(ServerFixture& f) {
  auto controller = f.connect("demo-share");
  auto joined = controller->next<p::State>(kDeadline);
  REQUIRE(joined);
  REQUIRE(joined->role == p::Role::control);
  auto stalled = f.connect("demo-share");
  REQUIRE(controller->next_frame(kDeadline));
  controller->send(p::Speed{20});
  controller->send(p::Play{});
  std::uint32_t last = 0;
  int frames = 0;
  for (; frames < 15; ++frames) {
    auto h = controller->next_frame(kDeadline);
    REQUIRE(h);
    CHECK(h->frame >= last);
    last = h->frame;
  }
  CHECK(last > 0);
  auto other = f.connect();
  CHECK(other->next_frame(kDeadline));
}
}  // namespace

TEST_CASE("a client that stops reading does not stall the others", "[net][session][gl]") {
  ServerFixture f(2000);
  check_stalled_member_does_not_stall(f);
}

TEST_CASE("a client that stops reading does not stall the others while the file is indexed",
          "[net][session][gl]") {
  net::DatasetOptions dopt;  // about 20 frames playable at once, then one more per step
  dopt.initial_index_bytes = std::uint64_t{1} << 20;
  dopt.index_step_bytes = std::uint64_t{64} << 10;
  ServerFixture f(2000, {}, {}, dopt);
  check_stalled_member_does_not_stall(f);
}

TEST_CASE("shared sessions: first controls, others watch, control can be handed over", "[net][session][gl]") {
  ServerFixture f;
  auto a = f.connect("lab");
  auto sa = a->next<p::State>(kDeadline);
  REQUIRE(sa);
  CHECK(sa->role == p::Role::control);
  // A first frame: the dataset is indexed, so seeks are not refused as `not_ready`.
  REQUIRE(a->next_frame(kDeadline));
  auto b = f.connect("lab");
  auto sb = b->next<p::State>(kDeadline);
  REQUIRE(sb);
  CHECK(sb->role == p::Role::watch);
  CHECK(sb->session == "lab");
  CHECK(sb->controller == sa->client);
  b->send(p::Play{});
  auto err = b->next<p::Error>(kDeadline);
  REQUIRE(err);
  CHECK(err->code == "not_controller");
  // Both see the controller's seek.
  a->send(p::Seek{11});
  std::optional<p::FrameHeader> ha;
  do ha = a->next_frame(kDeadline);
  while (ha && ha->frame != 11);
  REQUIRE(ha);
  std::optional<p::FrameHeader> hb;
  do hb = b->next_frame(kDeadline);
  while (hb && hb->frame != 11);
  REQUIRE(hb);
  // Hand over.
  a->send(p::GiveControl{sb->client});
  auto now_b = b->next<p::State>(kDeadline);
  while (now_b && now_b->role != p::Role::control) now_b = b->next<p::State>(kDeadline);
  REQUIRE(now_b);
  b->send(p::Seek{2});
  auto hb2 = b->next_frame(kDeadline);
  while (hb2 && hb2->frame != 2) hb2 = b->next_frame(kDeadline);
  REQUIRE(hb2);
  a->send(p::Seek{4});
  auto err2 = a->next<p::Error>(kDeadline);
  REQUIRE(err2);
  CHECK(err2->code == "not_controller");
  a->send(p::TakeControl{});
  auto back = a->next<p::State>(kDeadline);
  while (back && back->role != p::Role::control) back = a->next<p::State>(kDeadline);
  REQUIRE(back);
}

TEST_CASE("screenshots arrive as kind 2 PNG, synopbond and progress arrive", "[net][session][gl]") {
  ServerFixture f;
  auto c = f.connect();
  auto sb = c->next<p::SynopBond>(kDeadline);
  REQUIRE(sb);
  CHECK(sb->columns > 0);
  CHECK(sb->strand_lengths.size() == f.dataset->topology().strand_count());
  CHECK(sb->bonded.size() == static_cast<std::size_t>(sb->col_to - sb->col_from));
  c->send(p::Screenshot{p::ImageFormat::png, 200, 120});
  auto shot = c->read_until(
      [](const Received& m) {
        auto h = m.header();
        return h && h->kind == p::FrameKind::screenshot_png;
      },
      kDeadline);
  REQUIRE(shot);
  CHECK(shot->header()->width == 200);
  CHECK(shot->bytes[p::FrameHeader::kSize + 1] == 'P');  // \x89PNG
}

TEST_CASE("REST and WebSocket checks over the socket: origin, ids, image, graceful close",
          "[net][session][gl]") {
  ServerFixture f;
  CHECK(http_get(f.port(), "/api/health").status == 200);
  REQUIRE(f.dataset->wait_ready(std::chrono::seconds(60)));
  auto img =
      http_get(f.port(), "/api/datasets/" + f.dataset->id() + "/frames/0/image?level=4&width=200&height=100");
  CHECK(img.status == 200);
  CHECK(img.content_type == "image/jpeg");
  CHECK(http_get(f.port(), "/ws?dataset=..%2fetc").status >= 400);
  CHECK_THROWS(WsClient(f.port(), f.ws_target(), "http://evil.example"));
  CHECK_THROWS(WsClient(f.port(), "/ws?dataset=nope"));
  CHECK_NOTHROW(WsClient(f.port(), f.ws_target(), "http://127.0.0.1:" + std::to_string(f.port())));
  auto c = f.connect();
  REQUIRE(c->next_frame(kDeadline));
  f.server->stop("test over");
  CHECK_FALSE(c->read_until([](const Received&) { return false; }, kDeadline));
  CHECK(c->close_reason().reason == "test over");
}

TEST_CASE("a growing trajectory: playback stops at the end, or follows new frames", "[net][session][gl]") {
  // Serve the first 40 of 80 frames; append the rest while a client plays with `follow` on.
  std::string tail;
  net::ServerConfig cfg;
  cfg.refresh_interval = std::chrono::milliseconds(200);
  ServerFixture f(80, cfg, [&tail](const std::filesystem::path& dir) {
    const auto path = dir / "trajectory.dat";
    std::ifstream in(path, std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t cut = 0;
    for (int k = 0; k <= 40; ++k) cut = all.find("t = ", cut + (k > 0));
    REQUIRE(cut != std::string::npos);
    tail = all.substr(cut);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << all.substr(0, cut);
  });
  auto c = f.connect();
  REQUIRE(c->next_frame(kDeadline));
  REQUIRE(c->last_state);
  CHECK(c->last_state->frames == 40);
  c->send(p::Speed{1e4});
  c->send(p::Play{});
  // Without follow, playback stops at the last frame there is.
  std::optional<p::State> stopped;
  do stopped = c->next<p::State>(kDeadline);
  while (stopped && !stopped->playing);
  while (stopped && stopped->playing) stopped = c->next<p::State>(kDeadline);
  REQUIRE(stopped);
  CHECK(stopped->frame == 39);
  c->send(p::Follow{true});
  c->send(p::Play{});
  {
    std::ofstream out(f.dataset->files().trajectory, std::ios::binary | std::ios::app);
    out << tail;
  }
  std::uint32_t highest = 0;
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < end && highest < 79)
    if (auto h = c->next_frame(kDeadline))
      highest = std::max(highest, h->frame);
    else
      break;
  CHECK(highest == 79);
  auto s = c->next<p::State>(kDeadline);
  REQUIRE(s);
  CHECK(s->frames == 80);
}

TEST_CASE("REST images frame the structure: levels 4 and 5 are centred and whole", "[net][session][gl]") {
  ServerFixture f;
  REQUIRE(f.dataset->wait_ready(std::chrono::seconds(60)));
  for (const char* level : {"4", "4.5", "5"}) {
    INFO("level " << level);
    const auto res =
        http_get(f.port(), "/api/datasets/" + f.dataset->id() + "/frames/0/image?level=" + level +
                               "&width=320&height=200&format=png");
    REQUIRE(res.status == 200);
    const auto img = renderer::decode_png(std::vector<std::uint8_t>(res.body.begin(), res.body.end()));
    REQUIRE(img.width == 320);
    // Bounding box of everything that is not the background (the corner pixel's colour).
    const std::uint8_t* bg = img.rgba.data();
    int x0 = img.width, y0 = img.height, x1 = -1, y1 = -1;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* px = &img.rgba[(std::size_t(y) * img.width + x) * 4];
        if (std::abs(px[0] - bg[0]) + std::abs(px[1] - bg[1]) + std::abs(px[2] - bg[2]) < 24) continue;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    REQUIRE(x1 >= 0);
    INFO("drawn box x " << x0 << ".." << x1 << ", y " << y0 << ".." << y1);
    CHECK(x0 > 0);
    CHECK(y0 > 0);
    CHECK(x1 < img.width - 1);
    CHECK(y1 < img.height - 1);
    CHECK(std::abs(0.5 * (x0 + x1) - 0.5 * img.width) < 0.1 * img.width);
    CHECK(std::abs(0.5 * (y0 + y1) - 0.5 * img.height) < 0.1 * img.height);
    CHECK((y1 - y0) > img.height / 3);  // framed, not a speck
  }
}

TEST_CASE("a seek answers at interactive quality, then the still view is refined once",
          "[net][session][gl]") {
  ServerFixture f;
  auto c = f.connect();
  REQUIRE(c->next_frame(kDeadline));  // the first image: full quality, nothing follows it
  CHECK_FALSE(c->next_frame(2s));
  c->send(p::Seek{9});
  auto fast = c->next_frame(kDeadline);
  REQUIRE(fast);
  CHECK(fast->frame == 9);
  const auto fast_image = c->last_payload;
  auto refined = c->next_frame(kDeadline);
  REQUIRE(refined);
  CHECK(refined->frame == 9);
  CHECK(refined->sequence > fast->sequence);
  CHECK(c->last_payload != fast_image);  // drawn again, at the full preset
  CHECK_FALSE(c->next_frame(2s));        // then nothing changes and nothing is rendered
}
