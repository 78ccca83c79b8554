// Hostile clients against a real server on loopback (llvmpipe renders): each case is a defect that once
// took the server down or starved its other users. Deadlines are generous; nothing asserts a speed.
#include <sys/socket.h>

#include <atomic>
#include <fstream>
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
  storm.send(p::Hello{640, 360, 80});
  constexpr int kSeeks = 20000;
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
  CHECK(received < kSeeks / 10);  // states were coalesced: far fewer than one per seek
  CHECK(f.server->metrics().ws_messages_coalesced_total > 0);
}
