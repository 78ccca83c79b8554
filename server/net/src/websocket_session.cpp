#include "websocket_session.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "synopset/protocol/messages.hpp"

namespace synopset::net {

WebsocketSession::WebsocketSession(tcp::socket&& socket, std::shared_ptr<SharedState> state,
                                   std::shared_ptr<Dataset> dataset, std::string session,
                                   std::shared_ptr<void> slot)
    : ws_(std::move(socket)),
      state_(std::move(state)),
      dataset_(std::move(dataset)),
      session_(std::move(session)),
      id_(state_->next_client_id()),
      slot_(std::move(slot)) {}

WebsocketSession::~WebsocketSession() {
  if (stream_) {
    stream_->leave(id_);
    state_->forget_stream(stream_);
  }
  state_->remove_client(id_);
  spdlog::debug("ws {}: gone", id_);
}

void WebsocketSession::run(http::request<http::string_body> request) {
  const auto& cfg = state_->config();
  websocket::stream_base::timeout timeout =
      websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeout.idle_timeout = cfg.idle_timeout;
  timeout.keep_alive_pings = true;
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& res) { res.set(http::field::server, "synopset"); }));
  ws_.read_message_max(cfg.max_message_bytes);
  ws_.auto_fragment(false);  // stack-notes: ~10x throughput for large binary frames
  ws_.async_accept(request, beast::bind_front_handler(&WebsocketSession::on_accept, shared_from_this()));
}

void WebsocketSession::on_accept(beast::error_code ec) {
  if (ec) return spdlog::debug("ws accept: {}", ec.message());
  if (!state_->add_client(shared_from_this())) {
    closing_ = true;
    ws_.async_close({websocket::close_code::try_again_later, "too many sessions"},
                    [self = shared_from_this()](beast::error_code) {});
    return;
  }
  stream_ = state_->stream_for(dataset_, session_);
  stream_->join(shared_from_this());
  joined_ = true;
  spdlog::info("ws {}: joined {} session '{}' on dataset {}", id_, stream_->shared() ? "shared" : "private",
               stream_->name(), dataset_->id());
  do_read();
}

void WebsocketSession::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&WebsocketSession::on_read, shared_from_this()));
}

void WebsocketSession::on_read(beast::error_code ec, std::size_t) {
  if (ec == websocket::error::closed || ec == asio::error::operation_aborted || ec == asio::error::eof)
    return;
  if (ec) {
    // message_too_big and friends: Beast has already failed the connection with the right close code.
    spdlog::info("ws {}: read: {}", id_, ec.message());
    return;
  }
  state_->metrics().ws_messages_received_total++;
  if (!ws_.got_text()) {
    buffer_.consume(buffer_.size());
    reply_error("bad_message", "binary messages are not accepted; send JSON text");
  } else {
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    on_message(text);
  }
  do_read();
}

void WebsocketSession::on_message(const std::string& text) {
  auto parsed = protocol::parse_client_message(text);
  if (!parsed) return reply_error(parsed.error.code, parsed.error.message);
  stream_->on_message(id_, std::move(*parsed.message));
}

void WebsocketSession::reply_error(const std::string& code, const std::string& message) {
  state_->metrics().ws_errors_sent_total++;
  send_text(std::make_shared<const std::string>(
      protocol::to_json(protocol::ServerMessage{protocol::Error{code, message}})));
}

void WebsocketSession::send_text(std::shared_ptr<const std::string> text, Coalesce kind) {
  asio::post(ws_.get_executor(), [self = shared_from_this(), text, kind] { self->enqueue({text, kind}); });
}

void WebsocketSession::send_binary(std::shared_ptr<const std::vector<std::uint8_t>> data) {
  asio::post(ws_.get_executor(), [self = shared_from_this(), data] { self->enqueue({data}); });
}

void WebsocketSession::close(const std::string& reason) {
  asio::post(ws_.get_executor(), [self = shared_from_this(), reason] { self->do_close(reason); });
}

void WebsocketSession::abort() {
  asio::post(ws_.get_executor(), [self = shared_from_this()] { self->do_abort(); });
}

void WebsocketSession::do_abort() {
  closing_ = true;
  drop_waiting();
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
  beast::get_lowest_layer(ws_).close();
}

void WebsocketSession::drop_waiting() {
  queue_.erase(queue_.begin() + (writing_ ? 1 : 0), queue_.end());
}

void WebsocketSession::enqueue(Payload payload) {
  if (closing_) return;
  if (payload.kind != Coalesce::none) {
    // Replace a waiting message of the same kind in place (never the one being written).
    const auto first = queue_.begin() + (writing_ ? 1 : 0);
    const auto same =
        std::find_if(first, queue_.end(), [&](const Payload& q) { return q.kind == payload.kind; });
    if (same != queue_.end()) {
      state_->metrics().ws_messages_coalesced_total++;
      *same = std::move(payload);
      return;
    }
  }
  if (queue_.size() >= state_->config().max_queued_messages) {
    spdlog::warn("ws {}: client is not reading ({} messages queued); closing", id_, queue_.size());
    return do_close("client too slow: send queue full");
  }
  queue_.push_back(std::move(payload));
  if (!writing_) do_write();
}

void WebsocketSession::do_write() {
  writing_ = true;
  const auto& front = queue_.front().data;
  auto handler = beast::bind_front_handler(&WebsocketSession::on_write, shared_from_this());
  if (const auto* text = std::get_if<0>(&front)) {
    ws_.text(true);
    ws_.async_write(asio::buffer(**text), std::move(handler));
  } else {
    ws_.binary(true);
    ws_.async_write(asio::buffer(*std::get<1>(front)), std::move(handler));
  }
}

void WebsocketSession::on_write(beast::error_code ec, std::size_t bytes) {
  writing_ = false;
  queue_.pop_front();  // the message just written: nothing else removes the front while writing_
  if (ec) {
    queue_.clear();
    return spdlog::debug("ws {}: write: {}", id_, ec.message());
  }
  state_->metrics().bytes_sent_total += bytes;
  if (!queue_.empty() && !closing_) do_write();
}

void WebsocketSession::do_close(const std::string& reason) {
  if (closing_) return;
  closing_ = true;
  const bool slow = reason.rfind("client too slow", 0) == 0;
  if (slow && writing_) {
    // A write is stuck on a client that does not read: cut the connection (pending operations abort).
    return do_abort();
  }
  // Keep only the write in flight; Beast sends the close frame after it.
  drop_waiting();
  websocket::close_reason cr{slow ? websocket::close_code::policy_error : websocket::close_code::going_away,
                             reason.substr(0, 120)};
  ws_.async_close(cr, [self = shared_from_this()](beast::error_code) {});
}

}  // namespace synopset::net
