#pragma once
// Private: the live comparisons of a server (issue 25), by name: which stream shows which view, and the
// master's last snapshot. A thin, thread-safe registry; the decisions are StreamPolicy's (lockstep.hpp).
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "lockstep.hpp"
#include "synopset/net/dataset_registry.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::net {

class Stream;

/// Comparisons by name (SharedState has one). Each holds per view the stream that shows it (weak: a
/// stream that goes away simply drops out; a later join of the same view replaces it) and the master's
/// last snapshot. Thread-safe; streams are called (they post to their strands) after the lock is released.
class Comparisons {
 public:
  explicit Comparisons(const DatasetRegistry& datasets) : datasets_(datasets) {}

  /// Joins `stream` as view join.index: refused when a dataset is unknown (`not_found`), its strand count
  /// differs from the first's (`not_comparable`, naming both) or the name is held by a live comparison of
  /// other datasets (`bad_compare`); `retry` while a dataset is still loading.
  CompareJoined join(const protocol::CompareJoin& join, const std::shared_ptr<Stream>& stream);
  /// The master of `name` (`from`, if it still is) published: each follower gets it (Stream::follow_master).
  void publish(const std::string& name, const Stream* from, std::shared_ptr<const MasterSnapshot> snapshot);
  /// A follower's (`from`) command for the master of `name` (Stream::from_follower).
  void to_master(const std::string& name, const Stream* from, protocol::ClientMessage message);

 private:
  struct Entry {
    std::vector<std::string> datasets;
    std::vector<std::weak_ptr<Stream>> views;  ///< per index
    std::shared_ptr<const MasterSnapshot> last;
  };
  /// The view `from` holds in `e`, or -1.
  static long index_of(const Entry& e, const Stream* from);
  std::optional<protocol::Error> check(const protocol::CompareJoin& join, bool& retry) const;
  const DatasetRegistry& datasets_;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace synopset::net
