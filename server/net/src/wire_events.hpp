#pragma once
// Private: analysis events as the protocol names them, for the WebSocket `events` message and REST.
#include <vector>

#include "synopset/analysis/events.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::net {

/// The `events` message for `events` of a structure with topology `top`, in the same order: the kind's
/// name, the strand's 1-based id (0 for an event of the whole structure), frame and text unchanged.
/// The one mapping from analysis events to the wire: the WebSocket message and REST `/events` use it.
protocol::Events wire_events(const std::vector<analysis::Event>& events, const trajectory::Topology& top);

}  // namespace synopset::net
