// Stream: the periodic part — frames appended to the trajectory, progress, SynopBond, events.
#include <algorithm>

#include "stream.hpp"

namespace synopset::net {
namespace {
constexpr double kSynopbondIntervalS = 1.0;  ///< refinements while the analysis runs
constexpr double kEventsIntervalS = 2.0;
}  // namespace

void Stream::tick() {
  asio::dispatch(strand_, [self = shared_from_this()] {
    const double now = self->now_s();
    if (!self->dataset_->ready()) return self->send_progress();
    const std::size_t frames = self->dataset_->frame_count();
    if (!self->ready_) {
      self->ready_ = true;
      self->playback_.set_frame_count(frames, now);
      self->broadcast_state();
      for (auto& m : self->members_)
        if (m.greeted) self->send_synopbond(m);
      self->send_events(nullptr);
      self->maybe_render();
      return;
    }
    if (frames != self->playback_.clock().frame_count()) {
      self->playback_.set_frame_count(frames, now);
      self->broadcast_state();
      self->maybe_render();
    }
    const auto table = self->dataset_->table();
    const auto bp = table->progress();
    if (!bp.complete || bp.done != self->events_frames_sent_) self->send_progress();
    if (now - self->last_synopbond_s_ >= kSynopbondIntervalS || bp.complete) {
      bool sent = false;
      for (auto& m : self->members_)
        if (m.greeted && m.synopbond_done != bp.done) {
          self->send_synopbond(m);
          sent = true;
        }
      if (sent) self->last_synopbond_s_ = now;
    }
    if (bp.done != self->events_frames_sent_ &&
        (bp.complete || now - self->last_events_s_ >= kEventsIntervalS))
      self->send_events(nullptr);
  });
}

void Stream::send_progress() {
  const auto p = dataset_->progress();
  protocol::Progress msg;
  if (p.phase == DatasetProgress::Phase::failed) {
    if (!render_error_sent_) broadcast(protocol::Error{"dataset_failed", p.error});
    render_error_sent_ = true;
    return;
  }
  if (p.phase == DatasetProgress::Phase::indexing) {
    msg.stage = protocol::Stage::index;
    msg.done = p.index_fraction * 100.0;
    msg.total = 100.0;
    msg.per_second = p.index_per_second;
    msg.eta_s = p.index_eta_s;
  } else {
    msg.stage = protocol::Stage::bonds;
    msg.done = static_cast<double>(p.bonds.done);
    msg.total = static_cast<double>(p.bonds.total);
    msg.per_second = p.bonds.frames_per_second;
    msg.eta_s = p.bonds.eta_s;
  }
  broadcast(msg);
}

void Stream::send_synopbond(Member& m) {
  const auto table = dataset_->table();
  if (!table) return;
  const std::size_t frames = dataset_->frame_count();
  const std::size_t columns = std::min<std::size_t>(std::max(1, m.columns), std::max<std::size_t>(frames, 1));
  const auto buckets = table->columns(0, frames, columns);
  const auto& lengths = table->strand_lengths();
  protocol::SynopBond msg;
  msg.frames_total = static_cast<std::int64_t>(frames);
  msg.columns = static_cast<int>(buckets.size());
  msg.col_from = 0;
  msg.col_to = msg.columns;
  for (auto l : lengths) msg.strand_lengths.push_back(static_cast<int>(l));
  for (const auto& b : buckets) {
    msg.frame_ranges.emplace_back(static_cast<std::int64_t>(b.frame_from),
                                  static_cast<std::int64_t>(b.frame_to + 1));
    std::vector<double> row(lengths.size(), 0.0);
    if (b.frames_counted > 0)
      for (std::size_t s = 0; s < lengths.size(); ++s)
        row[s] = lengths[s] ? std::clamp(b.mean_bonded[s] / lengths[s], 0.0, 1.0) : 0.0;
    msg.bonded.push_back(std::move(row));
  }
  m.synopbond_done = table->progress().done;
  send(m, msg);
}

void Stream::send_events(Member* only) {
  const auto table = dataset_->table();
  if (!table) return;
  protocol::Events msg;
  const auto& top = dataset_->topology();
  for (const auto& e : dataset_->events())
    msg.events.push_back({e.frame, std::string(analysis::to_string(e.kind)),
                          e.strand < 0 ? 0 : top.strands[static_cast<std::size_t>(e.strand)].id, e.text});
  if (only) {
    send(*only, msg);
  } else {
    broadcast(msg);
    events_frames_sent_ = table->progress().done;
    last_events_s_ = now_s();
  }
}

}  // namespace synopset::net
