// Stream in a comparison (issue 25): carries the policy's comparison actions to the registry and the
// registry's calls to the policy, on the stream's strand.
#include "stream.hpp"

namespace synopset::net {

Stream::Clock::time_point Stream::shared_epoch() {
  static const Clock::time_point epoch = Clock::now();
  return epoch;
}

void Stream::follow_master(std::shared_ptr<const MasterSnapshot> snapshot) {
  asio::dispatch(strand_, [self = shared_from_this(), snapshot = std::move(snapshot)] {
    self->execute(self->policy_.master_changed(snapshot, self->now_s()));
  });
}

void Stream::from_follower(protocol::ClientMessage message) {
  asio::dispatch(strand_, [self = shared_from_this(), message = std::move(message)] {
    self->execute(self->policy_.compare_message(message, self->now_s()));
  });
}

void Stream::run(const action::JoinCompare& a) {
  // After the rest of this batch: its messages were decided before the join and go out first.
  asio::post(strand_, [self = shared_from_this(), a] {
    CompareJoined joined = self->comparisons_.join(a.join, self);
    joined.to = a.to;
    self->execute(self->policy_.compare_joined(joined, self->now_s()));
  });
}

void Stream::run(const action::PublishMaster& a) {
  comparisons_.publish(a.name, this, a.snapshot);
}

void Stream::run(const action::ToMaster& a) {
  comparisons_.to_master(a.name, this, a.message);
}

}  // namespace synopset::net
