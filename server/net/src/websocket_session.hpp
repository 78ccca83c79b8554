#pragma once
// Private: one WebSocket client (the Beast chat-multi example's websocket_session).
#include <deque>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "beast.hpp"
#include "client_link.hpp"
#include "shared_state.hpp"
#include "stream.hpp"

namespace synopset::net {

/// Reads client messages and hands them to its stream; writes the stream's messages from a small
/// queue on its own strand. Binary frames are bounded by the stream's ack rule; `state` and
/// `progress` are coalesced (at most one of each waits); the rest by config().max_queued_messages (a
/// client whose queue is still over it after coalescing is closed, the others are unaffected).
/// The message being written stays at the queue's front until its handler runs.
class WebsocketSession : public ClientLink, public std::enable_shared_from_this<WebsocketSession> {
 public:
  /// `slot` counts the connection against max_connections while the session lives.
  WebsocketSession(tcp::socket&& socket, std::shared_ptr<SharedState> state, std::shared_ptr<Dataset> dataset,
                   std::string session, std::shared_ptr<void> slot);
  ~WebsocketSession() override;

  /// Accepts the upgrade request and starts reading.
  void run(http::request<http::string_body> request);

  void send_text(std::shared_ptr<const std::string> text, Coalesce kind = Coalesce::none) override;
  void send_binary(std::shared_ptr<const std::vector<std::uint8_t>> data) override;
  void close(const std::string& reason) override;
  void abort() override;
  const std::string& client_id() const override { return id_; }

 private:
  struct Payload {
    std::variant<std::shared_ptr<const std::string>, std::shared_ptr<const std::vector<std::uint8_t>>> data;
    Coalesce kind = Coalesce::none;
  };
  void on_accept(beast::error_code ec);
  void do_read();
  void on_read(beast::error_code ec, std::size_t bytes);
  void on_message(const std::string& text);
  void reply_error(const std::string& code, const std::string& message);
  void enqueue(Payload payload);
  void do_write();
  void on_write(beast::error_code ec, std::size_t bytes);
  void do_close(const std::string& reason);
  void do_abort();
  /// Drops every queued message except the one being written (its handler still pops it).
  void drop_waiting();

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::shared_ptr<SharedState> state_;
  std::shared_ptr<Dataset> dataset_;
  std::string session_;
  std::string id_;
  std::shared_ptr<Stream> stream_;
  std::shared_ptr<void> slot_;
  std::deque<Payload> queue_;
  bool writing_ = false;  ///< an async_write of queue_.front() is in flight
  bool closing_ = false;
  bool joined_ = false;
};

}  // namespace synopset::net
