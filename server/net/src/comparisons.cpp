// The live comparisons by name (comparisons.hpp).
#include "comparisons.hpp"

#include <algorithm>

#include "stream.hpp"

namespace synopset::net {

long Comparisons::index_of(const Entry& e, const Stream* from) {
  for (std::size_t k = 0; k < e.views.size(); ++k)
    if (auto s = e.views[k].lock(); s && s.get() == from) return static_cast<long>(k);
  return -1;
}

std::optional<protocol::Error> Comparisons::check(const protocol::CompareJoin& join, bool& retry) const {
  std::size_t first_strands = 0;
  for (std::size_t k = 0; k < join.datasets.size(); ++k) {
    const auto d = datasets_.find(join.datasets[k]);
    if (!d) return protocol::Error{"not_found", "no dataset '" + join.datasets[k] + "'"};
    if (!d->ready()) {
      retry = true;
      continue;
    }
    const std::size_t strands = d->strand_lengths().size();
    if (k == 0) first_strands = strands;
    if (k > 0 && !retry && strands != first_strands)
      return protocol::Error{"not_comparable", not_comparable_message(join.datasets[0], first_strands,
                                                                      join.datasets[k], strands)};
  }
  return std::nullopt;
}

CompareJoined Comparisons::join(const protocol::CompareJoin& join, const std::shared_ptr<Stream>& stream) {
  CompareJoined out;
  if (auto error = check(join, out.retry)) {
    out.error = std::move(error);
    out.retry = false;
    return out;
  }
  if (out.retry) return out;
  const auto master = datasets_.find(join.datasets[0]);
  out.master_step_of = [master](std::size_t frame) { return master->step(frame); };
  const auto is_live = [](const Entry& e) {
    return std::any_of(e.views.begin(), e.views.end(), [](const auto& w) { return !w.expired(); });
  };
  std::lock_guard lock(mutex_);
  std::erase_if(entries_, [&](const auto& kv) { return kv.first != join.name && !is_live(kv.second); });
  auto& e = entries_[join.name];
  const bool live = is_live(e);
  if (live && e.datasets != join.datasets) {
    out.error = protocol::Error{"bad_compare", "comparison '" + join.name + "' is in use for other datasets"};
    return out;
  }
  if (!live) e = Entry{join.datasets, std::vector<std::weak_ptr<Stream>>(join.datasets.size()), nullptr};
  e.views[static_cast<std::size_t>(join.index)] = stream;
  if (join.index == 0) e.last = nullptr;  // a new master publishes anew
  out.master = e.last;
  return out;
}

void Comparisons::publish(const std::string& name, const Stream* from,
                          std::shared_ptr<const MasterSnapshot> snapshot) {
  std::vector<std::shared_ptr<Stream>> followers;
  {
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(name);
    if (it == entries_.end() || index_of(it->second, from) != 0) return;
    it->second.last = snapshot;
    for (std::size_t k = 1; k < it->second.views.size(); ++k)
      if (auto s = it->second.views[k].lock()) followers.push_back(std::move(s));
  }
  for (const auto& s : followers) s->follow_master(snapshot);
}

void Comparisons::to_master(const std::string& name, const Stream* from, protocol::ClientMessage message) {
  std::shared_ptr<Stream> master;
  {
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(name);
    if (it == entries_.end() || index_of(it->second, from) <= 0) return;
    master = it->second.views[0].lock();
  }
  if (master) master->from_follower(std::move(message));
}

}  // namespace synopset::net
