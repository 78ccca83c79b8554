#include "stream.hpp"

#include <algorithm>
#include <cstring>

#include <spdlog/spdlog.h>

#include "synopset/protocol/frame_header.hpp"
#include "synopset/renderer/image.hpp"

namespace synopset::net {
namespace {
Coalesce coalesce_kind(const protocol::ServerMessage& message) {
  if (std::holds_alternative<protocol::State>(message)) return Coalesce::state;
  if (std::holds_alternative<protocol::Progress>(message)) return Coalesce::progress;
  return Coalesce::none;
}

constexpr double kStateWhilePlayingS = 0.5;  ///< `state` refresh while only the frame changes
/// A still view shown at interactive quality (a seek, the end of playback, a level change) is drawn
/// again at full quality once it has stayed unchanged this long.
constexpr double kRefineAfterS = 0.25;
constexpr int kMaxColumns = 4096;

bool is_control(const protocol::ClientMessage& m) {
  return !std::holds_alternative<protocol::Hello>(m) && !std::holds_alternative<protocol::Ack>(m) &&
         !std::holds_alternative<protocol::Screenshot>(m) &&
         !std::holds_alternative<protocol::TakeControl>(m) &&
         !std::holds_alternative<protocol::GiveControl>(m);
}

std::shared_ptr<const std::vector<std::uint8_t>> make_frame(const playback::ViewState& v, std::uint32_t seq,
                                                            protocol::FrameKind kind, int width, int height,
                                                            const std::vector<std::uint8_t>& payload) {
  protocol::FrameHeader h;
  h.sequence = seq;
  h.frame = static_cast<std::uint32_t>(v.frame);
  h.step = v.step;
  h.level_milli = static_cast<std::uint32_t>(std::lround(v.level * 1000.0));
  h.width = static_cast<std::uint16_t>(width);
  h.height = static_cast<std::uint16_t>(height);
  h.payload_length = static_cast<std::uint32_t>(payload.size());
  h.kind = kind;
  const auto head = protocol::encode_header(h);
  auto out = std::make_shared<std::vector<std::uint8_t>>();
  out->resize(head.size() + payload.size());
  std::memcpy(out->data(), head.data(), head.size());
  if (!payload.empty()) std::memcpy(out->data() + head.size(), payload.data(), payload.size());
  return out;
}

std::uint64_t micros_since(std::chrono::steady_clock::time_point t0) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace

Stream::Stream(asio::any_io_executor executor, std::shared_ptr<Dataset> dataset, RenderService& render,
               Metrics& metrics, const ServerConfig& config, std::string name, bool shared)
    : strand_(asio::make_strand(executor)),
      timer_(strand_),
      dataset_(std::move(dataset)),
      render_(render),
      metrics_(metrics),
      config_(config),
      name_(std::move(name)),
      shared_(shared) {}

double Stream::now_s() const {
  return std::chrono::duration<double>(Clock::now() - epoch_).count();
}

Stream::Member* Stream::find(const std::string& id) {
  for (auto& m : members_)
    if (m.id == id) return &m;
  return nullptr;
}

void Stream::join(std::shared_ptr<ClientLink> client) {
  asio::dispatch(strand_, [self = shared_from_this(), client] {
    Member m;
    m.link = client;
    m.id = client->client_id();
    self->members_.push_back(m);
    if (self->controller_.empty()) self->controller_ = m.id;
    self->broadcast_state();
    self->tick();
  });
}

void Stream::leave(const std::string& client_id) {
  asio::dispatch(strand_, [self = shared_from_this(), client_id] {
    auto& ms = self->members_;
    ms.erase(std::remove_if(ms.begin(), ms.end(), [&](const Member& m) { return m.id == client_id; }),
             ms.end());
    if (self->controller_ == client_id) {
      // Control passes to the longest-watching client.
      self->controller_ = ms.empty() ? std::string() : ms.front().id;
      self->broadcast_state();
    }
  });
}

void Stream::on_message(const std::string& client_id, protocol::ClientMessage message) {
  asio::dispatch(strand_, [self = shared_from_this(), client_id, message = std::move(message)] {
    self->do_message(client_id, message);
  });
}

void Stream::do_message(const std::string& id, const protocol::ClientMessage& message) {
  Member* m = find(id);
  if (!m) return;
  namespace p = protocol;
  if (const auto* ack = std::get_if<p::Ack>(&message)) {
    while (!m->unacked.empty() && m->unacked.front() <= ack->seq) m->unacked.pop_front();
    deliver(*m);
    maybe_render();
    return;
  }
  if (const auto* hello = std::get_if<p::Hello>(&message)) {
    m->greeted = true;
    m->columns = std::clamp(hello->width, 1, kMaxColumns);
    if (id == controller_) playback_.apply(message, now_s());
    broadcast_state();
    if (ready_) {
      send_synopbond(*m);
      send_events(m);
    }
    deliver(*m);
    maybe_render();
    return;
  }
  if (const auto* shot = std::get_if<p::Screenshot>(&message)) return screenshot(id, *shot);
  if (std::holds_alternative<p::TakeControl>(message)) {
    controller_ = id;
    return broadcast_state();
  }
  if (const auto* give = std::get_if<p::GiveControl>(&message)) {
    if (id != controller_)
      return send(*m, p::Error{"not_controller", "only the controlling client can give control"});
    if (!find(give->to))
      return send(*m, p::Error{"no_such_client", "no client '" + give->to + "' in this session"});
    controller_ = give->to;
    return broadcast_state();
  }
  if (id != controller_) {
    // Viewers follow the controller's size; their resize/quality are not errors.
    if (std::holds_alternative<p::Resize>(message) || std::holds_alternative<p::Quality>(message)) return;
    return send(*m, p::Error{"not_controller",
                             "this client watches session '" + name_ + "'; send take_control to steer it"});
  }
  control_message(*m, message);
}

void Stream::control_message(Member& m, const protocol::ClientMessage& message) {
  if (!ready_ && is_control(message) && !std::holds_alternative<protocol::Resize>(message) &&
      !std::holds_alternative<protocol::Quality>(message)) {
    return send(m, protocol::Error{"not_ready", "the dataset is still being indexed"});
  }
  const auto applied = playback_.apply(message, now_s());
  if (applied.error) return send(m, *applied.error);
  if (applied.state_changed) broadcast_state();
  if (applied.view_changed) maybe_render();
}

void Stream::send(Member& m, const protocol::ServerMessage& message) {
  if (std::holds_alternative<protocol::Error>(message)) metrics_.ws_errors_sent_total++;
  if (auto link = m.link.lock())
    link->send_text(std::make_shared<const std::string>(protocol::to_json(message)), coalesce_kind(message));
}

void Stream::broadcast(const protocol::ServerMessage& message) {
  auto text = std::make_shared<const std::string>(protocol::to_json(message));
  for (auto& m : members_)
    if (auto link = m.link.lock()) link->send_text(text, coalesce_kind(message));
}

protocol::State Stream::state_for(const Member& m) const {
  protocol::State s = playback_.state(now_s());
  if (ready_) s.step = dataset_->step(static_cast<std::size_t>(s.frame));
  s.role = m.id == controller_ ? protocol::Role::control : protocol::Role::watch;
  s.session = name_;
  s.controller = controller_;
  s.client = m.id;
  s.dataset = dataset_->id();
  return s;
}

void Stream::broadcast_state() {
  const double now = now_s();
  for (auto& m : members_) send(m, state_for(m));
  protocol::State key = playback_.state(now);
  key.frame = 0;
  last_state_key_ = protocol::to_json(key) + controller_;
  last_state_s_ = now;
}

void Stream::schedule(double delay_s) {
  if (timer_armed_) return;
  timer_armed_ = true;
  timer_.expires_after(std::chrono::microseconds(static_cast<std::int64_t>(std::max(0.0, delay_s) * 1e6)));
  timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
    self->timer_armed_ = false;
    if (!ec) self->maybe_render();
  });
}

void Stream::maybe_render() {
  if (!ready_ || render_in_flight_ || members_.empty()) return;
  const double now = now_s();
  playback_.update(now);
  // A `state` when more than the frame changed (e.g. playback stopped at the end), and now and then
  // while playing so readouts stay right.
  protocol::State key = playback_.state(now);
  key.frame = 0;
  if (protocol::to_json(key) + controller_ != last_state_key_ ||
      (playback_.clock().playing() && now - last_state_s_ > kStateWhilePlayingS))
    broadcast_state();
  playback::ViewState view = playback_.view(now);
  view.step = dataset_->step(static_cast<std::size_t>(view.frame));
  const bool moving = playback_.moving(now);
  // Changes answer fast at interactive quality (only the very first image, with nothing to replace,
  // waits for full quality); a view that then stays still is refined once at full quality.
  auto quality = moving || last_frame_ ? renderer::Quality::interactive : renderer::Quality::full;
  if (last_view_ && view == *last_view_) {
    if (moving) return schedule(1.0 / config_.max_frames_per_second);
    if (!last_interactive_) return;  // nothing changed: nothing is rendered
    if (now - last_render_start_s_ < kRefineAfterS)
      return schedule(kRefineAfterS - (now - last_render_start_s_));
    quality = renderer::Quality::full;
  }
  const bool someone_can_take = std::any_of(members_.begin(), members_.end(), [](const Member& m) {
    return m.greeted && m.unacked.size() < kMaxUnacked && !m.link.expired();
  });
  if (!someone_can_take) return;  // an ack will call us again
  const double min_interval = 1.0 / config_.max_frames_per_second;
  if (last_render_start_s_ >= 0 && now - last_render_start_s_ < min_interval) {
    schedule(min_interval - (now - last_render_start_s_));
    return;
  }
  if (!builder_) builder_ = std::make_shared<SceneBuilder>(dataset_);
  render_in_flight_ = true;
  last_render_start_s_ = now;
  last_view_ = view;
  last_interactive_ = quality == renderer::Quality::interactive;
  render_.post([self = shared_from_this(), builder = builder_, view, quality](RenderContext& ctx) {
    std::shared_ptr<const std::vector<std::uint8_t>> frame;
    std::string error = ctx.error;
    if (ctx.renderer) {
      try {
        const auto t0 = std::chrono::steady_clock::now();
        renderer::Scene scene;
        builder->build(view, quality, scene);
        ctx.renderer->render(scene, *ctx.image);
        const auto t1 = std::chrono::steady_clock::now();
        std::vector<std::uint8_t> jpeg;
        ctx.jpeg->encode_into(*ctx.image, view.jpeg_quality, jpeg);
        self->metrics_.render_us_total += micros_since(t0) - micros_since(t1);
        self->metrics_.encode_us_total += micros_since(t1);
        self->metrics_.frames_rendered_total++;
        frame =
            make_frame(view, 0, protocol::FrameKind::stream_jpeg, ctx.image->width, ctx.image->height, jpeg);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    if (!frame) self->metrics_.render_errors_total++;
    asio::post(self->strand_, [self, view, frame, error] { self->on_rendered(view, frame, error); });
  });
}

void Stream::on_rendered(playback::ViewState view, std::shared_ptr<const std::vector<std::uint8_t>> frame,
                         std::string error) {
  render_in_flight_ = false;
  if (!frame) {
    if (!render_error_sent_) broadcast(protocol::Error{"render_failed", error});
    render_error_sent_ = true;
    return;  // no retry until the view changes
  }
  render_error_sent_ = false;
  // The sequence number is patched into the shared buffer before anyone sees it.
  auto buf = std::const_pointer_cast<std::vector<std::uint8_t>>(frame);
  const std::uint32_t seq = ++seq_;
  for (int i = 0; i < 4; ++i) (*buf)[8 + i] = static_cast<std::uint8_t>(seq >> (8 * i));
  last_frame_ = frame;
  (void)view;
  for (auto& m : members_) deliver(m);
  maybe_render();
}

void Stream::deliver(Member& m) {
  if (!last_frame_ || !m.greeted || m.last_sent == seq_) return;
  if (m.unacked.size() >= kMaxUnacked) {
    metrics_.frames_skipped_total++;
    return;
  }
  auto link = m.link.lock();
  if (!link) return;
  m.unacked.push_back(seq_);
  m.last_sent = seq_;
  link->send_binary(last_frame_);
  metrics_.frames_sent_total++;
}

void Stream::screenshot(const std::string& id, const protocol::Screenshot& shot) {
  if (!ready_) return;
  Member* m = find(id);
  playback::ViewState view = playback_.view(now_s());
  view.step = dataset_->step(static_cast<std::size_t>(view.frame));
  if (shot.width > 0 && shot.height > 0) {
    view.width = shot.width;
    view.height = shot.height;
  }
  if (!builder_) builder_ = std::make_shared<SceneBuilder>(dataset_);
  std::weak_ptr<ClientLink> link = m ? m->link : std::weak_ptr<ClientLink>{};
  const bool png = shot.format == protocol::ImageFormat::png;
  const bool queued = render_.try_post_image(
      id, [self = shared_from_this(), builder = builder_, view, png, link](RenderContext& ctx) {
        std::string error = ctx.error;
        std::shared_ptr<const std::vector<std::uint8_t>> frame;
        if (ctx.renderer) {
          try {
            renderer::Scene scene;
            builder->build(view, renderer::Quality::full, scene);
            ctx.renderer->render(scene, *ctx.image);
            const auto bytes = png ? renderer::encode_png(*ctx.image) : ctx.jpeg->encode(*ctx.image, 95);
            frame = make_frame(
                view, 0, png ? protocol::FrameKind::screenshot_png : protocol::FrameKind::screenshot_jpeg,
                ctx.image->width, ctx.image->height, bytes);
          } catch (const std::exception& e) {
            error = e.what();
          }
        }
        if (auto l = link.lock()) {
          if (frame)
            l->send_binary(frame);
          else
            l->send_text(std::make_shared<const std::string>(
                protocol::to_json(protocol::ServerMessage{protocol::Error{"screenshot_failed", error}})));
        }
      });
  if (queued || !m) return;
  metrics_.images_refused_total++;
  send(*m, protocol::Error{"busy", "the render queue is full; ask for the screenshot again in a second"});
}

}  // namespace synopset::net
