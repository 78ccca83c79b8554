#include "stream.hpp"

#include <algorithm>

#include "pick_job.hpp"
#include "render_job.hpp"
#include "wire_events.hpp"

namespace synopset::net {

Stream::Stream(asio::any_io_executor executor, std::shared_ptr<Dataset> dataset, RenderService& render,
               Metrics& metrics, const ServerConfig& config, std::string name, bool shared,
               Comparisons& comparisons)
    : strand_(asio::make_strand(executor)),
      timer_(strand_),
      dataset_(std::move(dataset)),
      render_(render),
      metrics_(metrics),
      name_(std::move(name)),
      shared_(shared),
      comparisons_(comparisons),
      policy_({name_, dataset_->id(), config.max_frames_per_second, dataset_->options().palette},
              [d = dataset_.get()](std::size_t frame) { return d->step(frame); }) {}

double Stream::now_s() const {
  return std::chrono::duration<double>(Clock::now() - epoch_).count();
}

void Stream::join(std::shared_ptr<ClientLink> client) {
  asio::dispatch(strand_, [self = shared_from_this(), client] {
    self->links_.emplace_back(client->client_id(), client);
    self->execute(self->policy_.join(client->client_id(), self->now_s()));
    self->do_tick();
  });
}

void Stream::leave(const std::string& client_id) {
  asio::dispatch(strand_, [self = shared_from_this(), client_id] {
    std::erase_if(self->links_, [&](const auto& l) { return l.first == client_id; });
    self->execute(self->policy_.leave(client_id, self->now_s()));
  });
}

void Stream::on_message(const std::string& client_id, protocol::ClientMessage message) {
  asio::dispatch(strand_, [self = shared_from_this(), client_id, message = std::move(message)] {
    self->execute(self->policy_.message(client_id, message, self->now_s()));
  });
}

void Stream::tick() {
  asio::dispatch(strand_, [self = shared_from_this()] { self->do_tick(); });
}

void Stream::do_tick() {
  execute(policy_.tick(facts(), now_s()));
}

void Stream::execute(Actions actions) {
  for (const auto& a : actions) std::visit([this](const auto& x) { run(x); }, a);
}

std::shared_ptr<ClientLink> Stream::link(const std::string& id) const {
  for (const auto& [member, l] : links_)
    if (member == id) return l.lock();
  return nullptr;
}

void Stream::send_text(const std::string& to, std::shared_ptr<const std::string> text, Coalesce kind,
                       bool error) {
  auto one = [&](const std::shared_ptr<ClientLink>& l) {
    if (!l) return;
    if (error) metrics_.ws_errors_sent_total++;
    l->send_text(text, kind);
  };
  if (!to.empty()) return one(link(to));
  for (const auto& [member, l] : links_) one(l.lock());
}

void Stream::run(const action::Send& a) {
  send_text(a.to, std::make_shared<const std::string>(protocol::to_json(a.message)), a.coalesce,
            std::holds_alternative<protocol::Error>(a.message));
}

void Stream::run(const action::SendSynopBond& a) {
  const auto table = dataset_->table();
  if (!table) return;
  const protocol::ServerMessage msg = synopbond_message(*table, a.columns);
  send_text(a.to, std::make_shared<const std::string>(protocol::to_json(msg)), Coalesce::none, false);
}

void Stream::run(const action::SendEvents& a) {
  const auto events = wire_events(dataset_->events(), dataset_->topology());
  std::vector<std::int64_t> frames;
  for (const auto& e : events.events) frames.push_back(e.frame);
  policy_.events_sent(frames, now_s());
  const protocol::ServerMessage msg = events;
  send_text(a.to, std::make_shared<const std::string>(protocol::to_json(msg)), Coalesce::none, false);
}

void Stream::run(const action::SendFrame& a) {
  auto l = link(a.to);
  if (!l) return;
  l->send_binary(a.frame);
  metrics_.frames_sent_total++;
}

void Stream::run(const action::SkipFrame&) {
  metrics_.frames_skipped_total++;
}

std::shared_ptr<scene::SceneBuilder> Stream::builder() {
  // A dataset replaces its source once a provisional design is replaced: draw from the new one.
  auto source = dataset_->source();
  if (!builder_ || &builder_->source() != source.get())
    builder_ = std::make_shared<scene::SceneBuilder>(std::move(source));
  return builder_;
}

void Stream::run(const action::Render& a) {
  RenderJob job;
  job.builder = builder();
  job.dataset = dataset_;
  job.view = a.view;
  job.quality = a.quality;
  job.jpeg_quality = a.view.jpeg_quality;
  job.frame_kind = protocol::FrameKind::stream_jpeg;
  job.keep_scene = true;
  submit_frame(render_, metrics_, std::move(job), [self = shared_from_this()](RenderResult r) {
    asio::post(self->strand_, [self, r = std::move(r)] {
      self->execute(self->policy_.rendered(r.bytes, r.message, self->now_s(), r.counts, r.scene));
    });
  });
}

void Stream::run(const action::Pick& a) {
  // Answered from the render thread straight to the member (ClientLink is thread-safe), as screenshots;
  // then the policy may send that member's next pick.
  std::weak_ptr<ClientLink> to = link(a.to);
  PickJob job{dataset_, a.scene, a.pick, a.seq, a.frame, a.step};
  submit_pick(render_, std::move(job), [self = shared_from_this(), to, id = a.to](protocol::ServerMessage m) {
    if (auto l = to.lock()) {
      if (std::holds_alternative<protocol::Error>(m)) self->metrics_.ws_errors_sent_total++;
      l->send_text(std::make_shared<const std::string>(protocol::to_json(m)));
    }
    asio::post(self->strand_, [self, id] { self->execute(self->policy_.pick_done(id)); });
  });
}

void Stream::run(const action::Screenshot& a) {
  const bool png = a.format == protocol::ImageFormat::png;
  RenderJob job;
  job.builder = builder();
  job.dataset = dataset_;
  job.view = a.view;
  job.encoding = png ? ImageEncoding::png : ImageEncoding::jpeg;
  job.jpeg_quality = 95;
  job.frame_kind = png ? protocol::FrameKind::screenshot_png : protocol::FrameKind::screenshot_jpeg;
  // Sent from the render thread straight to the member (ClientLink is thread-safe).
  std::weak_ptr<ClientLink> to = link(a.to);
  submit_image(render_, metrics_, a.to, std::move(job), [self = shared_from_this(), to](RenderResult r) {
    auto l = to.lock();
    if (!l) return;
    if (r.bytes) return l->send_binary(std::move(r.bytes));
    const bool refused = r.error == RenderError::busy || r.error == RenderError::image_too_large;
    const protocol::Error e{refused ? to_code(r.error) : "screenshot_failed", r.message};
    self->metrics_.ws_errors_sent_total++;
    l->send_text(std::make_shared<const std::string>(protocol::to_json(protocol::ServerMessage{e})));
  });
}

void Stream::run(const action::ArmTimer& a) {
  timer_.expires_at(epoch_ +
                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.at_s)));
  timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
    if (!ec) self->execute(self->policy_.timer(self->now_s()));
  });
}

}  // namespace synopset::net
