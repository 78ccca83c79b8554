#pragma once
// Private: one HTTP connection; upgrades /ws requests to a WebsocketSession.
#include <memory>
#include <optional>

#include "beast.hpp"
#include "shared_state.hpp"

namespace synopset::net {

/// Reads requests with header and body limits, answers them through handle_request (images through
/// the render thread), and hands WebSocket upgrades to a WebsocketSession after checking the Origin,
/// the dataset and the session limit.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, std::shared_ptr<SharedState> state);
  void run();

 private:
  void do_read();
  void on_read(beast::error_code ec, std::size_t bytes);
  void upgrade(http::request<http::string_body> req);
  void answer(const HttpResponse& r, bool head, bool keep_alive, unsigned version);
  void render_image(const ImageRequest& ir, bool keep_alive, unsigned version);
  void on_write(bool close, beast::error_code ec, std::size_t bytes);
  void do_close();

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::shared_ptr<SharedState> state_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<http::response<http::string_body>> response_;
};

/// Accepts connections and starts an HttpSession for each on its own strand.
class Listener : public std::enable_shared_from_this<Listener> {
 public:
  /// Binds; throws std::runtime_error naming the address on failure.
  Listener(asio::io_context& ioc, tcp::endpoint endpoint, std::shared_ptr<SharedState> state);
  void run();
  void stop();
  unsigned short port() const { return port_; }

 private:
  void do_accept();
  void on_accept(beast::error_code ec, tcp::socket socket);
  asio::io_context& ioc_;
  tcp::acceptor acceptor_;
  std::shared_ptr<SharedState> state_;
  unsigned short port_ = 0;
};

}  // namespace synopset::net
