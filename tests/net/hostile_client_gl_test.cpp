// Hostile clients against a real server on loopback (llvmpipe renders): each case is a defect that once
// took the server down or starved its other users. Deadlines are generous; nothing asserts a speed.
#include <sys/socket.h>

#include <atomic>
#include <fstream>
#include <future>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server_fixture.hpp"

using namespace synopset;
using namespace synopset::testing;
using namespace std::chrono_literals;
namespace p = synopset::protocol;

namespace {
constexpr auto kDeadline = 60s;

/// A WebSocket client with a tiny receive buffer that writes and does not read: what a browser
/// scrubbing the timeline over a slow SSH tunnel looks like to the server.
struct SlowReader {
  asio::io_context ioc;
  websocket::stream<tcp::socket> ws{ioc};
  SlowReader(unsigned short port, const std::string& target) {
    auto& s = ws.next_layer();
    s.open(tcp::v4());
    s.set_option(asio::socket_base::receive_buffer_size(2048));
    s.connect({asio::ip::make_address("127.0.0.1"), port});
    ws.handshake("127.0.0.1:" + std::to_string(port), target);
    timeval tv{60, 0};  // a read that never completes fails the test instead of hanging it
    setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  void send(const p::ClientMessage& m) {
    ws.text(true);
    ws.write(asio::buffer(p::to_json(m)));
  }
};

long rss_anon_kb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "RssAnon:" && in >> value) return value;
    in.ignore(1 << 10, '\n');
  }
  return -1;
}

std::string json_code(const std::string& body) {
  auto j = nlohmann::json::parse(body, nullptr, false);
  return j.is_object() && j.contains("error") ? j["error"].value("code", "") : "";
}
}  // namespace

TEST_CASE("a seek storm from a client that does not read: the server survives, the client is not cut",
          "[net][hostile][gl]") {
  ServerFixture f(2000);
  REQUIRE(f.dataset->wait_ready(kDeadline));
  SlowReader storm(f.port(), f.ws_target());
  storm.send(p::Hello{640, 360, 80, std::nullopt});
  constexpr int kSeeks = 30000;
  for (int i = 0; i < kSeeks; ++i) storm.send(p::Seek{i % 1999});
  storm.send(p::Seek{1234});
  // Other users are served meanwhile.
  CHECK(http_get(f.port(), "/api/health").status == 200);
  auto other = f.connect();
  CHECK(other->next_frame(kDeadline));
  // The storm's queue was coalesced, not overflowed: reading now, it sees the last seek.
  beast::flat_buffer buffer;
  bool saw_last = false;
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  int received = 0;
  while (!saw_last && std::chrono::steady_clock::now() < end) {
    buffer.consume(buffer.size());
    beast::error_code ec;
    storm.ws.read(buffer, ec);
    REQUIRE_FALSE(ec);
    ++received;
    if (!storm.ws.got_text()) continue;
    auto m = p::parse_server_message(beast::buffers_to_string(buffer.data())).message;
    if (m && std::holds_alternative<p::State>(*m)) saw_last = std::get<p::State>(*m).frame == 1234;
  }
  CHECK(saw_last);
  INFO(received << " messages received for " << kSeeks << " seeks");
  CHECK(f.server->metrics().ws_messages_coalesced_total > 0);
}

TEST_CASE("the render queue is bounded: images wait at most 8 server-wide and 1 per owner",
          "[net][hostile][gl]") {
  net::RenderService render;
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<int> ran{0};
  render.post([gate](net::RenderContext&) { gate.wait(); });  // the render thread is busy
  while (render.queued() > 0) std::this_thread::sleep_for(1ms);
  auto job = [&ran](net::RenderContext&) { ran++; };
  CHECK(render.try_post_image("a", job));
  CHECK_FALSE(render.try_post_image("a", job));  // one per owner
  for (int i = 1; i < 8; ++i) CHECK(render.try_post_image("o" + std::to_string(i), job));
  CHECK_FALSE(render.try_post_image("late", job));  // eight are waiting
  render.post(job);                                 // stream frames are never refused
  CHECK(render.queued() == 9);
  CHECK(render.cancel_waiting() == 9);     // shutdown drops what waits
  CHECK(render.try_post_image("a", job));  // and gives the owners their slots back
  release.set_value();
  render.drain();
  CHECK(ran == 1);
}

TEST_CASE("an image flood gets 503 busy with Retry-After, a playing viewer keeps its frames",
          "[net][hostile][gl]") {
  ServerFixture f(2000);
  REQUIRE(f.dataset->wait_ready(kDeadline));
  auto viewer = f.connect();
  REQUIRE(viewer->next_frame(kDeadline));
  viewer->send(p::Speed{30});
  viewer->send(p::Play{});
  const std::string target =
      "/api/datasets/" + f.dataset->id() + "/frames/5/image?level=6&width=1024&height=1024";
  constexpr int kRequests = 30;
  std::vector<HttpAnswer> answers(kRequests);
  std::vector<std::thread> flood;
  std::atomic<bool> go{false};
  for (int i = 0; i < kRequests; ++i)
    flood.emplace_back([&, i] {
      while (!go) std::this_thread::yield();
      answers[i] = http_get(f.port(), target);
    });
  go = true;
  // Frames keep coming while the images are rendered (stream frames go first).
  int frames = 0;
  for (; frames < 5; ++frames)
    if (!viewer->next_frame(kDeadline)) break;
  CHECK(frames == 5);
  for (auto& t : flood) t.join();
  int ok = 0, busy = 0;
  for (const auto& a : answers) {
    if (a.status == 200) ++ok;
    if (a.status == 503 && json_code(a.body) == "busy") ++busy;
  }
  CHECK(ok >= 1);
  CHECK(busy >= 1);
  CHECK(ok + busy == kRequests);
  CHECK(f.server->metrics().images_refused_total == std::uint64_t(busy));
}

TEST_CASE("images over 3840x2160 are refused, a large one gives its memory back", "[net][hostile][gl]") {
  ServerFixture f(50);
  REQUIRE(f.dataset->wait_ready(kDeadline));
  const std::string base = "/api/datasets/" + f.dataset->id() + "/frames/3/image?level=6";
  auto big = http_get(f.port(), base + "&width=4096&height=4096");
  CHECK(big.status == 400);
  CHECK(json_code(big.body) == "image_too_large");
  auto c = f.connect("", 8192, 8192);
  auto e = c->next<p::Error>(kDeadline);
  REQUIRE(e);
  CHECK(e->code == "image_too_large");
  // A screenshot over the bound is refused the same way.
  auto ok = f.connect();
  REQUIRE(ok->next_frame(kDeadline));
  ok->send_text(R"({"type":"screenshot","format":"png","width":4000,"height":4000})");
  auto se = ok->next<p::Error>(kDeadline);
  REQUIRE(se);
  CHECK(se->code == "image_too_large");

  const long before = rss_anon_kb();
  CHECK(http_get(f.port(), base + "&width=3840&height=2160&format=png").status == 200);
  f.render->drain();  // the renderer gives the memory back once nothing waits
  const long after = rss_anon_kb();
  INFO("RssAnon before " << before / 1024 << " MB, after a 3840x2160 image " << after / 1024 << " MB");
  CHECK(after - before < 100 * 1024);
}

TEST_CASE("foreign Host names get 403 bad_host, this server's names pass on any port", "[net][hostile]") {
  net::ServerConfig config;
  config.allowed_hosts = {"lab.example"};
  ServerFixture f(20, config);
  const auto with_host = [&](const std::string& host) {
    return http_get(f.port(), "/api/datasets", {{http::field::host, host}});
  };
  auto evil = with_host("evil.example:" + std::to_string(f.port()));
  CHECK(evil.status == 403);
  CHECK(json_code(evil.body) == "bad_host");
  CHECK(with_host("localhost:1234").status == 200);  // an SSH tunnel's port
  CHECK(with_host("[::1]").status == 200);
  CHECK(with_host("lab.example:443").status == 200);
  // Health probes name the pod's address: exempt.
  CHECK(http_get(f.port(), "/api/health", {{http::field::host, "10.1.2.3:8080"}}).status == 200);
  // WebSocket: the Origin's name decides, not its port.
  CHECK_NOTHROW(WsClient(f.port(), f.ws_target(), "http://localhost:5555"));
  CHECK_NOTHROW(WsClient(f.port(), f.ws_target(), "https://lab.example"));
  CHECK_THROWS(WsClient(f.port(), f.ws_target(), "http://evil.example:" + std::to_string(f.port())));
}

TEST_CASE("connections over --max-connections are closed at once, freed slots serve again",
          "[net][hostile]") {
  net::ServerConfig config;
  config.max_connections = 3;
  ServerFixture f(20, config);
  asio::io_context ioc;
  const tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), f.port());
  std::vector<std::unique_ptr<tcp::socket>> idle;
  for (int i = 0; i < 3; ++i) {
    idle.push_back(std::make_unique<tcp::socket>(ioc));
    idle.back()->connect(ep);
  }
  std::this_thread::sleep_for(200ms);  // the server has accepted them
  tcp::socket extra(ioc);
  extra.connect(ep);
  char byte = 0;
  beast::error_code ec;
  extra.read_some(asio::buffer(&byte, 1), ec);  // closed by the server: EOF, not a hang
  CHECK((ec == asio::error::eof || ec == asio::error::connection_reset));
  CHECK(f.server->metrics().connections_refused_total >= 1);
  idle.clear();
  std::this_thread::sleep_for(200ms);
  CHECK(http_get(f.port(), "/api/health").status == 200);
}
