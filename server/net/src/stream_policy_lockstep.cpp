// StreamPolicy in a comparison (issue 25): joining one, the master publishing its playback session, a
// follower drawing the master's view in lockstep and sending its controller's commands on.
#include "stream_policy.hpp"

namespace synopset::net {
namespace {

namespace p = protocol;

bool same_comparison(const p::CompareJoin& a, const p::CompareJoin& b) {
  return a.name == b.name && a.datasets == b.datasets && a.index == b.index;
}

}  // namespace

void StreamPolicy::request_compare(const std::string& member, const p::CompareJoin& join, double) {
  const auto k = static_cast<std::size_t>(join.index);
  if (join.datasets.at(k) != settings_.dataset_id)
    return send(member, p::Error{"bad_compare", "view " + std::to_string(k) + " of comparison '" + join.name +
                                                    "' shows '" + join.datasets[k] + "', this stream '" +
                                                    settings_.dataset_id + "'"});
  if (compare_ && compare_->joined && same_comparison(compare_->join, join)) {
    // The same view again (a reconnect, a fresh hello): the master's hello may change the clock.
    if (join.index == 0 && join.clock && *join.clock != compare_->clock) {
      compare_->clock = *join.clock;
      publish_master();
    }
    return;
  }
  Compare c;
  c.join = join;
  c.asked_by = member;
  c.clock = join.clock.value_or(p::CompareClock::step);
  compare_ = std::move(c);
  out_.push_back(action::JoinCompare{member, join});
}

void StreamPolicy::retry_compare() {
  if (!compare_ || !compare_->retry) return;
  compare_->retry = false;
  out_.push_back(action::JoinCompare{compare_->asked_by, compare_->join});
}

Actions StreamPolicy::compare_joined(const CompareJoined& joined, double now) {
  if (!compare_ || compare_->joined) return take();
  if (joined.retry) {
    compare_->retry = true;
    return take();
  }
  if (joined.error) {
    send(joined.to, *joined.error);
    compare_.reset();
    return take();
  }
  compare_->joined = true;
  compare_->master_step_of = joined.master_step_of;
  if (compare_->join.index == 0) {
    publish_master();
  } else if (joined.master) {
    compare_->master = joined.master->session;
    compare_->clock = joined.master->clock;
  }
  broadcast_state(now);
  maybe_render(now);
  return take();
}

Actions StreamPolicy::master_changed(std::shared_ptr<const MasterSnapshot> master, double now) {
  if (!compare_ || !compare_->joined || compare_->join.index == 0 || !master) return take();
  compare_->master = master->session;
  compare_->clock = master->clock;
  // A `state` when more than the frame changed, or when a still master moved (a seek): its frame is news.
  const p::State shown = shown_state(now);
  if (state_key(now) != last_state_key_ ||
      (!shown.playing && shown.compare->master_frame != compare_->stated)) {
    broadcast_state(now);
    compare_->stated = shown.compare->master_frame;
  }
  maybe_render(now);
  return take();
}

Actions StreamPolicy::compare_message(const p::ClientMessage& message, double now) {
  if (compare_ && compare_->joined && compare_->join.index == 0) apply_control("", message, now);
  return take();
}

bool StreamPolicy::following() const {
  return compare_ && compare_->joined && compare_->join.index > 0 && compare_->master;
}

bool StreamPolicy::forward_to_master(const p::ClientMessage& message) {
  if (!compare_ || !compare_->joined || compare_->join.index == 0 || !drives_master(message)) return false;
  p::ClientMessage forwarded = message;
  if (const auto* seek = std::get_if<p::Seek>(&message); seek && following())
    forwarded = p::Seek{master_frame_for(compare_->clock, seek->frame, master_frames(), own_frames())};
  out_.push_back(action::ToMaster{compare_->join.name, std::move(forwarded)});
  return true;
}

void StreamPolicy::publish_master() {
  if (!compare_ || !compare_->joined || compare_->join.index != 0) return;
  out_.push_back(action::PublishMaster{compare_->join.name, std::make_shared<const MasterSnapshot>(
                                                                MasterSnapshot{playback_, compare_->clock})});
}

RunFrames StreamPolicy::own_frames() const {
  return {ready_ ? playback_.clock().frame_count() : 0, step_of_};
}

RunFrames StreamPolicy::master_frames() const {
  if (!following() || !compare_->master_step_of) return {};
  return {compare_->master->clock().frame_count(), compare_->master_step_of};
}

p::State StreamPolicy::shown_state(double now) const {
  p::State own = playback_.state(now);
  if (!compare_ || !compare_->joined) return own;
  p::CompareState c{
      compare_->join.name, compare_->join.index, compare_->join.datasets, compare_->clock, 0, 0};
  if (!following()) {
    c.master_frame = own.frame;
    c.master_step = ready_ ? step_of_(static_cast<std::size_t>(own.frame)) : 0;
    own.compare = c;
    return own;
  }
  const p::State master = compare_->master->state(now);
  const auto m = master_frames();
  c.master_frame = master.frame;
  c.master_step = m.frames > 0 ? m.step_of(static_cast<std::size_t>(master.frame)) : 0;
  p::State s = followed_state(master, own, lockstep_frame_of(compare_->clock, master.frame, m, own_frames()));
  s.compare = c;
  return s;
}

playback::ViewState StreamPolicy::shown_view(double now) const {
  playback::ViewState own = playback_.view(now);
  if (!following()) return own;
  const playback::ViewState master = compare_->master->view(now);
  return followed_view(master, own,
                       lockstep_frame_of(compare_->clock, master.frame, master_frames(), own_frames()));
}

bool StreamPolicy::shown_moving(double now) const {
  return following() ? compare_->master->moving(now) : playback_.moving(now);
}

bool StreamPolicy::shown_playing() const {
  return following() ? compare_->master->clock().playing() : playback_.clock().playing();
}

void StreamPolicy::update_playback(double now) {
  playback_.update(now);
  // The follower's copy of the master's session runs the same clock: at the end it stops as the master's.
  if (following()) compare_->master->update(now);
}

}  // namespace synopset::net
