// StreamPolicy: `pick` — which image a member means, and whether its scene is still kept.
#include "stream_policy.hpp"

namespace synopset::net {

namespace p = protocol;

void StreamPolicy::keep_for_pick(std::shared_ptr<const renderer::Scene> scene) {
  if (!last_view_) return;
  // The view of the one render in flight is the one this image shows.
  pickable_.push_back({seq_, last_view_->frame, last_view_->step, std::move(scene)});
  if (pickable_.size() > kPickableImages) pickable_.erase(pickable_.begin());
}

void StreamPolicy::pick(Member& m, const p::Pick& pick) {
  // Without a seq: the last image this member was sent (it may be behind the stream by its window).
  const std::uint32_t seq = pick.seq.value_or(m.last_sent);
  if (seq == 0 || seq > m.last_sent)
    return send(m.id,
                p::Error{"no_image", "pick: image " + std::to_string(seq) + " was not sent to this client"});
  for (const auto& kept : pickable_) {
    if (kept.seq != seq) continue;
    if (!kept.scene) break;
    action::Pick job{m.id, pick, seq, kept.frame, kept.step, kept.scene};
    if (m.picking) {
      m.next_pick = std::move(job);
    } else {
      m.picking = true;
      out_.push_back(std::move(job));
    }
    return;
  }
  send(m.id, p::Error{"no_image", "pick: image " + std::to_string(seq) + " is no longer kept (the last " +
                                      std::to_string(kPickableImages) + " images are)"});
}

Actions StreamPolicy::pick_done(const std::string& id) {
  Member* m = find(id);
  if (!m) return {};
  m->picking = false;
  if (m->next_pick) {
    m->picking = true;
    out_.push_back(std::move(*m->next_pick));
    m->next_pick.reset();
  }
  return take();
}

}  // namespace synopset::net
