#pragma once
// Private: one HTTP connection; upgrades /ws requests to a WebsocketSession.
#include <memory>
#include <optional>

#include "beast.hpp"
#include "shared_state.hpp"

namespace synopset::net {

/// Reads requests with header and body limits, answers them through handle_request (images through
/// the render thread, heavy queries through the background workers), and hands WebSocket upgrades to a
/// WebsocketSession after checking the Origin, the dataset and the session limit.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  /// `slot` counts this connection against max_connections while it is open.
  HttpSession(tcp::socket&& socket, std::shared_ptr<SharedState> state, std::shared_ptr<void> slot);
  void run();

 private:
  void do_read();
  void on_read(beast::error_code ec, std::size_t bytes);
  void upgrade(http::request<http::string_body> req);
  /// 403 `bad_host` unless the Host header names this server (see host_allowed).
  bool host_ok(const http::request<http::string_body>& req);
  void answer(const HttpResponse& r, bool head, bool keep_alive, unsigned version);
  /// An answer whose body is r.file, sent from the file (a video); 410 `gone` when it cannot be opened.
  void answer_file(const HttpResponse& r, bool head, bool keep_alive, unsigned version);
  template <typename Body>
  void write(std::shared_ptr<http::response<Body>> res, bool keep_alive);
  void render_image(const ImageRequest& ir, bool keep_alive, unsigned version);
  /// Runs the request's work on its budget and answers on this session's strand.
  void run_background(BackgroundRequest br, bool head, bool keep_alive, unsigned version);
  void on_write(bool close, beast::error_code ec, std::size_t bytes);
  void do_close();

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::shared_ptr<SharedState> state_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<void> response_;  ///< the response being written (string or file body)
  std::shared_ptr<void> slot_;
  std::string id_;  ///< owner of this connection's render jobs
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
  /// Out of file descriptors: logs (at most once a minute) and accepts again after kAcceptBackoff.
  void back_off(const beast::error_code& ec);
  asio::io_context& ioc_;
  tcp::acceptor acceptor_;
  asio::steady_timer backoff_;
  std::optional<std::chrono::steady_clock::time_point> last_out_of_descriptors_;
  std::shared_ptr<SharedState> state_;
  unsigned short port_ = 0;
};

}  // namespace synopset::net
