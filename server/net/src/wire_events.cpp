#include "wire_events.hpp"

#include <cassert>

namespace synopset::net {

protocol::Events wire_events(const std::vector<analysis::Event>& events, const trajectory::Topology& top) {
  protocol::Events out;
  out.events.reserve(events.size());
  for (const auto& e : events) {
    assert(e.strand < static_cast<std::int32_t>(top.strand_count()) && "wire_events: strand out of range");
    const int strand = e.strand < 0 ? 0 : top.strands[static_cast<std::size_t>(e.strand)].id;
    out.events.push_back({e.frame, std::string(analysis::to_string(e.kind)), strand, e.text});
  }
  return out;
}

}  // namespace synopset::net
