#pragma once
// A small blocking WebSocket/HTTP client for the server tests and the benchmark (loopback only).
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "synopset/protocol/frame_header.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::testing {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

/// One message received: text (JSON) or binary (frame header + image).
struct Received {
  bool binary = false;
  std::string text;
  std::vector<std::uint8_t> bytes;
  std::optional<protocol::FrameHeader> header() const {
    return binary ? protocol::decode_header(bytes.data(), bytes.size()) : std::nullopt;
  }
  std::optional<protocol::ServerMessage> message() const {
    if (binary) return std::nullopt;
    auto r = protocol::parse_server_message(text);
    return r.message;
  }
};

class WsClient {
 public:
  /// Connects to ws://127.0.0.1:port + target; throws on failure. `origin` empty: no Origin header.
  WsClient(unsigned short port, const std::string& target, const std::string& origin = "") : ws_(ioc_) {
    tcp::resolver resolver(ioc_);
    beast::get_lowest_layer(ws_).expires_after(30s);
    beast::get_lowest_layer(ws_).connect(resolver.resolve("127.0.0.1", std::to_string(port)));
    beast::get_lowest_layer(ws_).expires_never();
    beast::get_lowest_layer(ws_).socket().set_option(tcp::no_delay(true));
    ws_.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
      if (!origin.empty()) req.set(http::field::origin, origin);
    }));
    ws_.read_message_max(256u << 20);
    ws_.auto_fragment(false);
    ws_.handshake("127.0.0.1:" + std::to_string(port), target);
  }

  void send(const protocol::ClientMessage& m) { send_text(protocol::to_json(m)); }
  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(asio::buffer(text));
  }

  /// Waits up to `timeout` for one message; empty on timeout (the read stays pending: the next call
  /// goes on waiting for the same message, the connection stays usable) or on close or error (then
  /// error() says why).
  std::optional<Received> read(std::chrono::milliseconds timeout) {
    if (error_) return std::nullopt;
    if (!pending_) {
      pending_ = true;
      done_ = false;
      buffer_.consume(buffer_.size());
      ws_.async_read(buffer_, [this](beast::error_code e, std::size_t) {
        read_ec_ = e;
        done_ = true;
      });
    }
    ioc_.restart();
    ioc_.run_for(timeout);
    if (!done_) return std::nullopt;
    pending_ = false;
    if (read_ec_) {
      error_ = read_ec_;
      return std::nullopt;
    }
    Received r;
    r.binary = ws_.got_binary();
    const auto data = buffer_.data();
    const auto* p = static_cast<const std::uint8_t*>(data.data());
    if (r.binary)
      r.bytes.assign(p, p + data.size());
    else
      r.text.assign(reinterpret_cast<const char*>(p), data.size());
    return r;
  }

  /// Reads until `pred` accepts a message or the deadline passes.
  template <typename Pred>
  std::optional<Received> read_until(Pred pred, std::chrono::milliseconds deadline) {
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (std::chrono::steady_clock::now() < end && !error_) {
      auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      auto r = read(std::max(left, 1ms));
      if (!r) return std::nullopt;
      if (pred(*r)) return r;
    }
    return std::nullopt;
  }

  /// Next stream frame (kind 0), acknowledging it; other messages are skipped (the last state kept).
  std::optional<protocol::FrameHeader> next_frame(std::chrono::milliseconds deadline, bool ack = true) {
    auto r = read_until(
        [this](const Received& m) {
          if (auto s = m.message(); s && std::holds_alternative<protocol::State>(*s))
            last_state = std::get<protocol::State>(*s);
          auto h = m.header();
          return h && h->kind == protocol::FrameKind::stream_jpeg;
        },
        deadline);
    if (!r) return std::nullopt;
    auto h = r->header();
    last_payload.assign(r->bytes.begin() + protocol::FrameHeader::kSize, r->bytes.end());
    if (ack) send(protocol::Ack{h->sequence});
    return h;
  }

  /// Next JSON message of the given type.
  template <typename T>
  std::optional<T> next(std::chrono::milliseconds deadline) {
    auto r = read_until(
        [](const Received& m) {
          auto s = m.message();
          return s && std::holds_alternative<T>(*s);
        },
        deadline);
    if (!r) return std::nullopt;
    return std::get<T>(*r->message());
  }

  beast::error_code error() const { return error_; }
  websocket::close_reason close_reason() const { return ws_.reason(); }
  beast::tcp_stream& socket() { return beast::get_lowest_layer(ws_); }

  std::optional<protocol::State> last_state;
  std::vector<std::uint8_t> last_payload;

 private:
  asio::io_context ioc_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  beast::error_code error_;
  beast::error_code read_ec_;
  bool pending_ = false;
  bool done_ = false;
};

/// One HTTP request over loopback; returns status and body (and content type and the other headers).
struct HttpAnswer {
  int status = 0;
  std::string body;
  std::string content_type;
  std::vector<std::pair<std::string, std::string>> headers;
  /// The value of header `name` (case-sensitive as sent), empty when absent.
  std::string header(const std::string& name) const {
    for (const auto& [k, v] : headers)
      if (k == name) return v;
    return {};
  }
};
inline HttpAnswer http_request(unsigned short port, http::verb method, const std::string& target,
                               const std::string& body = {},
                               const std::vector<std::pair<http::field, std::string>>& headers = {}) {
  asio::io_context ioc;
  beast::tcp_stream s(ioc);
  tcp::resolver resolver(ioc);
  s.expires_after(120s);
  s.connect(resolver.resolve("127.0.0.1", std::to_string(port)));
  http::request<http::string_body> req{method, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  for (const auto& [k, v] : headers) req.set(k, v);
  if (!body.empty() || method == http::verb::post) {
    req.body() = body;
    req.prepare_payload();
  }
  http::write(s, req);
  beast::flat_buffer b;
  http::response_parser<http::string_body> p;
  p.body_limit(512u << 20);
  http::read(s, b, p);
  auto res = p.release();
  beast::error_code ec;
  s.socket().shutdown(tcp::socket::shutdown_both, ec);
  HttpAnswer a{
      static_cast<int>(res.result_int()), res.body(), std::string(res[http::field::content_type]), {}};
  for (const auto& f : res) a.headers.emplace_back(std::string(f.name_string()), std::string(f.value()));
  return a;
}
/// GET over loopback.
inline HttpAnswer http_get(unsigned short port, const std::string& target,
                           const std::vector<std::pair<http::field, std::string>>& headers = {}) {
  return http_request(port, http::verb::get, target, {}, headers);
}

}  // namespace synopset::testing
