#include "http_session.hpp"

#include <spdlog/spdlog.h>

#include "render_job.hpp"
#include "websocket_session.hpp"

namespace synopset::net {

namespace {
constexpr auto kAcceptBackoff = std::chrono::milliseconds(100);  ///< after EMFILE/ENFILE
constexpr auto kOutOfDescriptorsLogEvery = std::chrono::minutes(1);

/// Whether a page at `origin` may open a WebSocket or change state (POST, DELETE): one served under one of
/// this server's host names (any port), or a configured origin. Non-browser clients send no Origin.
bool origin_allowed(const std::string& origin, const ServerConfig& cfg) {
  if (origin.empty()) return true;
  bool ok = host_allowed(host_name_from_origin(origin), cfg.host, cfg.allowed_hosts);
  for (const auto& o : cfg.allowed_origins) ok = ok || origin == o || o == "*";
  return ok;
}

/// The REST answer for a rendered image or its error.
HttpResponse image_response(const RenderResult& r, bool png) {
  switch (r.error) {
    case RenderError::none:
      break;
    case RenderError::busy: {
      auto busy = error_response(503, "busy", r.message);
      busy.headers.emplace_back("Retry-After", "1");
      return busy;
    }
    case RenderError::image_too_large:
      return error_response(400, "image_too_large", r.message);
    case RenderError::renderer_unavailable:
      return error_response(503, "renderer_unavailable", r.message);
    case RenderError::render_failed:
      return error_response(500, "render_failed", r.message);
  }
  HttpResponse res;
  res.content_type = png ? "image/png" : "image/jpeg";
  res.body.assign(r.bytes->begin(), r.bytes->end());
  return res;
}
}  // namespace

HttpSession::HttpSession(tcp::socket&& socket, std::shared_ptr<SharedState> state, std::shared_ptr<void> slot)
    : stream_(std::move(socket)),
      state_(std::move(state)),
      slot_(std::move(slot)),
      id_("h" + state_->next_client_id()) {}

void HttpSession::run() {
  asio::dispatch(stream_.get_executor(),
                 beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
}

void HttpSession::do_read() {
  parser_.emplace();
  parser_->body_limit(state_->config().max_body_bytes);
  parser_->header_limit(static_cast<std::uint32_t>(state_->config().max_header_bytes));
  stream_.expires_after(state_->config().http_timeout);
  http::async_read(stream_, buffer_, *parser_,
                   beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

void HttpSession::on_read(beast::error_code ec, std::size_t) {
  if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == asio::error::operation_aborted)
    return do_close();
  if (ec) {
    // Oversized header or body, malformed request: answer once, then close.
    const int status = ec == http::error::body_limit || ec == http::error::header_limit ? 413 : 400;
    return answer(error_response(status, status == 413 ? "too_large" : "bad_request", ec.message()), false,
                  false, 11);
  }
  auto req = parser_->release();
  state_->metrics().http_requests_total++;
  if (!host_ok(req)) return;
  if (websocket::is_upgrade(req)) return upgrade(std::move(req));
  HttpRequest hr{std::string(req.method_string()), std::string(req.target()),
                 std::string(req[http::field::origin])};
  if (req.method() != http::verb::get && req.method() != http::verb::head &&
      req.method() != http::verb::options && !origin_allowed(hr.origin, state_->config()))
    return answer(error_response(403, "bad_origin",
                                 "origin " + hr.origin.substr(0, 100) + " may not change anything here"),
                  false, false, req.version());
  hr.body = std::move(req.body());
  beast::error_code peer_ec;
  const auto peer = stream_.socket().remote_endpoint(peer_ec);
  if (!peer_ec) hr.peer = peer.address().to_string();
  auto outcome = handle_request(hr, state_->api());
  if (auto* ir = std::get_if<ImageRequest>(&outcome))
    return render_image(*ir, req.keep_alive(), req.version());
  if (auto* br = std::get_if<BackgroundRequest>(&outcome))
    return run_background(std::move(*br), req.method() == http::verb::head, req.keep_alive(), req.version());
  answer(std::get<HttpResponse>(outcome), req.method() == http::verb::head, req.keep_alive(), req.version());
}

bool HttpSession::host_ok(const http::request<http::string_body>& req) {
  const auto& cfg = state_->config();
  // Health probes (kubelet, Docker) name the pod's address; the answer says nothing about the data.
  if (req.target() == "/api/health") return true;
  const std::string host(req[http::field::host]);
  if (host_allowed(host_name_from_header(host), cfg.host, cfg.allowed_hosts)) return true;
  const std::string shown = host.substr(0, 100);
  spdlog::warn("http: refused Host '{}' (DNS rebinding?); allow it with --allowed-host", shown);
  answer(
      error_response(403, "bad_host",
                     "host '" + shown + "' is not a name of this server; start it with --allowed-host NAME"),
      false, false, req.version());
  return false;
}

void HttpSession::upgrade(http::request<http::string_body> req) {
  const auto& cfg = state_->config();
  const Target t = parse_target(std::string(req.target()));
  auto refuse = [&](int status, const char* code, const std::string& msg) {
    answer(error_response(status, code, msg), false, false, req.version());
  };
  if (!t.ok) return refuse(400, "bad_path", t.error);
  if (t.segments.size() != 1 || t.segments[0] != "ws")
    return refuse(404, "not_found", "WebSocket endpoint is /ws");
  // Origin: a page served under one of this server's host names (any port), or a configured origin.
  // Non-browser clients send no Origin.
  const std::string origin(req[http::field::origin]);
  if (!origin_allowed(origin, cfg))
    return refuse(403, "bad_origin", "origin " + origin + " may not open a WebSocket here");
  std::string id = t.query.count("dataset") ? t.query.at("dataset") : "";
  if (id.empty() && state_->datasets().all().size() == 1) id = state_->datasets().all().front()->id();
  if (!valid_dataset_id(id))
    return refuse(400, "bad_dataset_id", "give ?dataset=ID (a name of [A-Za-z0-9._-])");
  auto dataset = state_->datasets().find(id);
  if (!dataset) return refuse(404, "not_found", "no dataset '" + id + "'");
  const std::string session = t.query.count("session") ? t.query.at("session") : "";
  if (!session.empty() && !valid_dataset_id(session))
    return refuse(400, "bad_session", "session names are 1-128 characters of [A-Za-z0-9._-]");
  if (state_->stopping()) return refuse(503, "shutting_down", "the server is shutting down");
  stream_.expires_never();
  std::make_shared<WebsocketSession>(stream_.release_socket(), state_, dataset, session, std::move(slot_))
      ->run(std::move(req));
}

void HttpSession::answer(const HttpResponse& r, bool head, bool keep_alive, unsigned version) {
  if (!r.file.empty()) return answer_file(r, head, keep_alive, version);
  auto res =
      std::make_shared<http::response<http::string_body>>(static_cast<http::status>(r.status), version);
  res->set(http::field::server, "synopset");
  res->set(http::field::content_type, r.content_type);
  for (const auto& [k, v] : r.headers) res->set(k, v);
  res->keep_alive(keep_alive);
  if (head) {
    res->content_length(r.body.size());
  } else {
    res->body() = r.body;
    res->prepare_payload();
  }
  write(std::move(res), keep_alive);
}

void HttpSession::answer_file(const HttpResponse& r, bool head, bool keep_alive, unsigned version) {
  beast::error_code ec;
  http::file_body::value_type body;
  body.open(r.file.c_str(), beast::file_mode::scan, ec);
  if (ec)
    return answer(error_response(410, "gone", "the file is no longer there"), head, keep_alive, version);
  auto res = std::make_shared<http::response<http::file_body>>(static_cast<http::status>(r.status), version);
  res->set(http::field::server, "synopset");
  res->set(http::field::content_type, r.content_type);
  for (const auto& [k, v] : r.headers) res->set(k, v);
  res->keep_alive(keep_alive);
  res->content_length(body.size());
  if (!head) res->body() = std::move(body);
  write(std::move(res), keep_alive);
}

template <typename Body>
void HttpSession::write(std::shared_ptr<http::response<Body>> res, bool keep_alive) {
  response_ = res;
  http::async_write(stream_, *res,
                    beast::bind_front_handler(&HttpSession::on_write, shared_from_this(), !keep_alive));
}

void HttpSession::render_image(const ImageRequest& ir, bool keep_alive, unsigned version) {
  RenderJob job;
  job.dataset = ir.dataset;
  job.view.frame = static_cast<std::int64_t>(ir.frame);
  job.view.level = ir.level;
  job.view.width = ir.width;
  job.view.height = ir.height;
  job.quality = ir.quality;
  job.pbc = ir.pbc;
  job.encoding = ir.png ? ImageEncoding::png : ImageEncoding::jpeg;
  job.jpeg_quality = ir.jpeg_quality;
  // Rendered on the render thread, answered on this session's strand.
  submit_image(state_->render(), state_->metrics(), id_, std::move(job),
               [self = shared_from_this(), png = ir.png, keep_alive, version](RenderResult r) {
                 auto res = image_response(r, png);
                 asio::post(self->stream_.get_executor(), [self, res = std::move(res), keep_alive, version] {
                   self->answer(res, false, keep_alive, version);
                 });
               });
}

void HttpSession::run_background(BackgroundRequest br, bool head, bool keep_alive, unsigned version) {
  if (!state_->begin_background()) {
    auto r = error_response(503, "busy", "too many queries are being computed; ask again");
    r.headers.emplace_back("Retry-After", "1");
    return answer(r, head, keep_alive, version);
  }
  // The task holds this session; Server::stop waits for it (drain_background) before the executor goes.
  br.budget->post([self = shared_from_this(), work = std::move(br.work), head, keep_alive, version] {
    HttpResponse r;
    try {
      r = work();
    } catch (const std::exception& e) {
      r = error_response(500, "internal", e.what());
    }
    asio::post(self->stream_.get_executor(), [self, r = std::move(r), head, keep_alive, version] {
      self->answer(r, head, keep_alive, version);
    });
    self->state_->end_background();
  });
}

void HttpSession::on_write(bool close, beast::error_code ec, std::size_t) {
  response_.reset();
  if (ec) return;
  if (close) return do_close();
  do_read();
}

void HttpSession::do_close() {
  beast::error_code ec;
  stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
}

Listener::Listener(asio::io_context& ioc, tcp::endpoint endpoint, std::shared_ptr<SharedState> state)
    : ioc_(ioc),
      acceptor_(asio::make_strand(ioc)),
      backoff_(acceptor_.get_executor()),
      state_(std::move(state)) {
  beast::error_code ec;
  auto fail = [&](const char* what) {
    throw std::runtime_error("cannot " + std::string(what) + " " + endpoint.address().to_string() + ":" +
                             std::to_string(endpoint.port()) + ": " + ec.message());
  };
  acceptor_.open(endpoint.protocol(), ec);
  if (ec) fail("open");
  acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
  acceptor_.bind(endpoint, ec);
  if (ec) fail("bind");
  acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) fail("listen on");
  port_ = acceptor_.local_endpoint().port();
}

void Listener::run() {
  do_accept();
}

void Listener::stop() {
  asio::post(acceptor_.get_executor(), [self = shared_from_this()] {
    beast::error_code ec;
    self->acceptor_.close(ec);
    self->backoff_.cancel();
  });
}

void Listener::do_accept() {
  acceptor_.async_accept(asio::make_strand(ioc_),
                         beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
}

void Listener::on_accept(beast::error_code ec, tcp::socket socket) {
  if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
  if (ec == asio::error::no_descriptors ||
      ec == beast::error_code(ENFILE, asio::error::get_system_category()))
    return back_off(ec);
  if (!ec) {
    if (auto slot = state_->open_connection()) {
      // Frames and small commands must not wait for Nagle's algorithm against the peer's delayed ACK
      // (about 40 ms each way on loopback).
      beast::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<HttpSession>(std::move(socket), state_, std::move(slot))->run();
    } else {
      spdlog::debug("accept: {} connections open; closing a new one", state_->config().max_connections);
      beast::error_code ignored;
      socket.close(ignored);  // at once: a full server must not hold descriptors for late answers
    }
  }
  do_accept();
}

void Listener::back_off(const beast::error_code& ec) {
  const auto now = std::chrono::steady_clock::now();
  if (!last_out_of_descriptors_ || now - *last_out_of_descriptors_ > kOutOfDescriptorsLogEvery) {
    spdlog::error(
        "accept: {} (out of file descriptors); accepting again every {} ms, said at most once a minute",
        ec.message(), kAcceptBackoff.count());
    last_out_of_descriptors_ = now;
  }
  backoff_.expires_after(kAcceptBackoff);
  backoff_.async_wait([self = shared_from_this()](beast::error_code e) {
    if (!e) self->do_accept();
  });
}

}  // namespace synopset::net
