#include "stream_policy.hpp"

#include <algorithm>

#include "synopset/net/palette_message.hpp"
#include "synopset/protocol/frame_header.hpp"

namespace synopset::net {
namespace {

namespace p = protocol;

Coalesce coalesce_kind(const p::ServerMessage& message) {
  if (std::holds_alternative<p::State>(message)) return Coalesce::state;
  if (std::holds_alternative<p::Progress>(message)) return Coalesce::progress;
  return Coalesce::none;
}

/// Control messages that wait for the dataset (and that viewers may not send): all but the viewport
/// (resize, quality), which applies before the first frame and which viewers take from the controller.
bool needs_ready(const p::ClientMessage& m) {
  return !std::holds_alternative<p::Resize>(m) && !std::holds_alternative<p::Quality>(m);
}

}  // namespace

StreamPolicy::StreamPolicy(Settings settings, StepOf step_of)
    : settings_(std::move(settings)), step_of_(std::move(step_of)) {}

StreamPolicy::Member* StreamPolicy::find(const std::string& id) {
  for (auto& m : members_)
    if (m.id == id) return &m;
  return nullptr;
}

Actions StreamPolicy::take() {
  Actions out;
  out.swap(out_);
  return out;
}

Actions StreamPolicy::join(const std::string& id, double now_s) {
  Member m;
  m.id = id;
  members_.push_back(m);
  if (controller_.empty()) controller_ = id;
  broadcast_state(now_s);
  return take();
}

Actions StreamPolicy::leave(const std::string& id, double now_s) {
  std::erase_if(members_, [&](const Member& m) { return m.id == id; });
  if (controller_ == id) {
    // Control passes to the longest-watching member.
    controller_ = members_.empty() ? std::string() : members_.front().id;
    broadcast_state(now_s);
  }
  return take();
}

Actions StreamPolicy::message(const std::string& id, const p::ClientMessage& message, double now) {
  Member* m = find(id);
  if (!m) return {};
  if (const auto* ack = std::get_if<p::Ack>(&message)) {
    std::erase_if(m->unacked, [&](std::uint32_t s) { return s <= ack->seq; });
    deliver(*m);
    maybe_render(now);
  } else if (std::holds_alternative<p::Hello>(message)) {
    hello(*m, message, now);
  } else if (const auto* shot = std::get_if<p::Screenshot>(&message)) {
    screenshot(*m, *shot, now);
  } else if (const auto* what = std::get_if<p::Pick>(&message)) {
    pick(*m, *what);
  } else if (std::holds_alternative<p::TakeControl>(message)) {
    controller_ = id;
    broadcast_state(now);
  } else if (const auto* give = std::get_if<p::GiveControl>(&message)) {
    if (id != controller_) {
      send(id, p::Error{"not_controller", "only the controlling client can give control"});
    } else if (!find(give->to)) {
      send(id, p::Error{"no_such_client", "no client '" + give->to + "' in this session"});
    } else {
      controller_ = give->to;
      broadcast_state(now);
    }
  } else if (id != controller_) {
    // Viewers follow the controller's size; their resize/quality are not errors.
    if (needs_ready(message))
      send(id, p::Error{"not_controller", "this client watches session '" + settings_.name +
                                              "'; send take_control to steer it"});
  } else {
    control_message(*m, message, now);
  }
  return take();
}

void StreamPolicy::hello(Member& m, const p::ClientMessage& message, double now) {
  m.greeted = true;
  m.columns = std::clamp(std::get<p::Hello>(message).width, 1, kMaxColumns);
  const renderer::Palette before = palette(now);
  if (m.id == controller_) playback_.apply(message, now);
  if (const auto& join = std::get<p::Hello>(message).compare; join && m.id == controller_)
    request_compare(m.id, *join, now);
  broadcast_state(now);
  // The colours the pictures use: to this member now, to everyone when the controller changed them.
  const renderer::Palette after = palette(now);
  send(after != before ? std::string() : m.id, palette_message(after));
  if (ready_) {
    send_synopbond(m);
    send_events(m.id, now);
  }
  deliver(m);
  maybe_render(now);
}

renderer::Palette StreamPolicy::palette(double now) const {
  const auto chosen = playback_.view(now).palette;
  return chosen ? to_renderer(*chosen) : settings_.default_palette;
}

void StreamPolicy::control_message(Member& m, const p::ClientMessage& message, double now) {
  if (forward_to_master(message)) return;
  apply_control(m.id, message, now);
}

void StreamPolicy::apply_control(const std::string& to, const p::ClientMessage& message, double now) {
  if (!ready_ && needs_ready(message)) {
    if (!to.empty()) send(to, p::Error{"not_ready", "the dataset is still being indexed"});
    return;
  }
  const auto applied = playback_.apply(message, now);
  if (applied.error) {
    if (!to.empty()) send(to, *applied.error);
    return;
  }
  if (applied.state_changed) broadcast_state(now);
  if (applied.view_changed) maybe_render(now);
  publish_master();
}

void StreamPolicy::send(const std::string& to, p::ServerMessage message) {
  const auto kind = coalesce_kind(message);
  out_.push_back(action::Send{to, std::move(message), kind});
}

p::State StreamPolicy::state_for(const Member& m, double now) const {
  p::State s = shown_state(now);
  if (ready_) s.step = step_of_(static_cast<std::size_t>(s.frame));
  s.role = m.id == controller_ ? p::Role::control : p::Role::watch;
  s.session = settings_.name;
  s.controller = controller_;
  s.client = m.id;
  s.dataset = settings_.dataset_id;
  return s;
}

p::State StreamPolicy::state_key(double now) const {
  p::State key = shown_state(now);
  key.frame = 0;  // the frame alone changes with every image while playing
  if (key.compare) key.compare->master_frame = key.compare->master_step = 0;
  key.controller = controller_;
  return key;
}

void StreamPolicy::broadcast_state(double now) {
  for (const auto& m : members_) send(m.id, state_for(m, now));
  last_state_key_ = state_key(now);
  last_state_s_ = now;
}

playback::ViewState StreamPolicy::view_at(double now) const {
  playback::ViewState view = shown_view(now);
  view.step = step_of_(static_cast<std::size_t>(view.frame));
  return view;
}

void StreamPolicy::schedule(double at_s) {
  if (timer_armed_) return;
  timer_armed_ = true;
  out_.push_back(action::ArmTimer{at_s});
}

Actions StreamPolicy::timer(double now_s) {
  timer_armed_ = false;
  maybe_render(now_s);
  return take();
}

void StreamPolicy::maybe_render(double now) {
  if (!ready_ || render_in_flight_ || members_.empty()) return;
  update_playback(now);
  // A `state` when more than the frame changed (e.g. playback stopped at the end), and now and then
  // while playing so readouts stay right.
  if (state_key(now) != last_state_key_ || (shown_playing() && now - last_state_s_ > kStateWhilePlayingS))
    broadcast_state(now);
  const playback::ViewState view = view_at(now);
  const bool moving = shown_moving(now);
  const double min_interval = 1.0 / settings_.max_frames_per_second;
  // Changes answer fast at interactive quality (only the very first image, with nothing to replace,
  // waits for full quality); a view that then stays still is refined once at full quality.
  auto quality = moving || last_frame_ ? renderer::Quality::interactive : renderer::Quality::full;
  if (last_view_ && view == *last_view_) {
    if (moving) return schedule(now + min_interval);
    if (!last_interactive_) return;  // nothing changed: nothing is rendered
    if (now - last_render_start_s_ < kRefineAfterS) return schedule(last_render_start_s_ + kRefineAfterS);
    quality = renderer::Quality::full;
  }
  const bool someone_can_take = std::any_of(members_.begin(), members_.end(), [](const Member& m) {
    return m.greeted && m.unacked.size() < kMaxUnacked;
  });
  if (!someone_can_take) return;  // an ack will call us again
  if (last_render_start_s_ >= 0 && now - last_render_start_s_ < min_interval)
    return schedule(last_render_start_s_ + min_interval);
  render_in_flight_ = true;
  last_render_start_s_ = now;
  last_view_ = view;
  last_interactive_ = quality == renderer::Quality::interactive;
  out_.push_back(action::Render{view, quality});
}

Actions StreamPolicy::rendered(std::shared_ptr<std::vector<std::uint8_t>> frame, const std::string& error,
                               double now_s, std::optional<p::Counts> counts,
                               std::shared_ptr<const renderer::Scene> scene) {
  render_in_flight_ = false;
  if (!frame) {
    if (!render_error_sent_) send("", p::Error{"render_failed", error});
    render_error_sent_ = true;
    return take();  // no retry until the view changes
  }
  render_error_sent_ = false;
  // Numbered before anyone sees the buffer.
  p::write_sequence(*frame, ++seq_);
  keep_for_pick(std::move(scene));
  last_frame_ = std::move(frame);
  last_counts_ = std::move(counts);
  for (auto& m : members_) deliver(m);
  maybe_render(now_s);
  return take();
}

void StreamPolicy::deliver(Member& m) {
  if (!last_frame_ || !m.greeted || m.last_sent == seq_) return;
  if (m.unacked.size() >= kMaxUnacked) {
    out_.push_back(action::SkipFrame{m.id});
    return;
  }
  m.unacked.push_back(seq_);
  m.last_sent = seq_;
  // Not coalesced: each goes with its frame, and the ack window already bounds both.
  if (last_counts_) send(m.id, *last_counts_);
  out_.push_back(action::SendFrame{m.id, last_frame_});
}

void StreamPolicy::screenshot(const Member& m, const p::Screenshot& shot, double now) {
  if (!ready_) return;
  playback::ViewState view = view_at(now);
  if (shot.width > 0 && shot.height > 0) {
    view.width = shot.width;
    view.height = shot.height;
  }
  out_.push_back(action::Screenshot{m.id, view, shot.format});
}

Actions StreamPolicy::tick(const DatasetFacts& facts, double now) {
  facts_ = facts;
  retry_compare();
  if (!facts.ready) {
    send_progress();
    return take();
  }
  if (facts.strands != playback_.strands()) playback_.set_strands(facts.strands);
  if (!ready_) {
    ready_ = true;
    playback_.set_frame_count(facts.frames, now, facts.frames_expected);
    publish_master();
    broadcast_state(now);
    for (auto& m : members_)
      if (m.greeted) send_synopbond(m);
    send_events("", now);
    maybe_render(now);
    return take();
  }
  if (facts.frames != playback_.clock().frame_count() ||
      facts.frames_expected != playback_.clock().expected_frames()) {
    playback_.set_frame_count(facts.frames, now, facts.frames_expected);
    publish_master();
    broadcast_state(now);
    maybe_render(now);
  }
  if (!facts.bonds_complete || facts.bonds_done != events_frames_sent_) send_progress();
  if (now - last_synopbond_s_ >= kSynopbondIntervalS || facts.bonds_complete) {
    bool sent = false;
    for (auto& m : members_)
      if (m.greeted && m.synopbond_done != facts.bonds_done) {
        send_synopbond(m);
        sent = true;
      }
    if (sent) last_synopbond_s_ = now;
  }
  if (facts.bonds_done != events_frames_sent_ &&
      (facts.bonds_complete || now - last_events_s_ >= kEventsIntervalS))
    send_events("", now);
  return take();
}

void StreamPolicy::send_progress() {
  if (!facts_.failed) return send("", facts_.progress);
  if (!dataset_error_sent_) send("", p::Error{"dataset_failed", facts_.error});
  dataset_error_sent_ = true;
}

void StreamPolicy::send_synopbond(Member& m) {
  if (!facts_.has_table) return;
  m.synopbond_done = facts_.bonds_done;
  out_.push_back(action::SendSynopBond{m.id, m.columns});
}

void StreamPolicy::events_sent(const std::vector<std::int64_t>& frames, double now_s) {
  playback_.set_events(frames, now_s);
  publish_master();
}

void StreamPolicy::send_events(const std::string& to, double now) {
  if (!facts_.has_table) return;
  out_.push_back(action::SendEvents{to});
  if (!to.empty()) return;
  events_frames_sent_ = facts_.bonds_done;
  last_events_s_ = now;
}

}  // namespace synopset::net
