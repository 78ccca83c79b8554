// The one mapping from analysis events to the wire, against the protocol's `events` fixture.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "synopset/protocol/messages.hpp"
#include "wire_events.hpp"

using namespace synopset;
namespace p = synopset::protocol;

namespace {
std::string read_fixture(const std::string& name) {
  std::ifstream in(std::filesystem::path(SYNOPSET_PROTOCOL_FIXTURES) / name, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

trajectory::Topology two_strands(int first_id, int second_id) {
  trajectory::Topology top;
  top.strands.resize(2);
  top.strands[0].id = first_id;
  top.strands[1].id = second_id;
  return top;
}
}  // namespace

TEST_CASE("wire_events gives the events fixture: kind names, 1-based strand ids, 0 for the structure",
          "[net][events]") {
  const auto fixture = p::parse_server_message(read_fixture("events.json"));
  REQUIRE(fixture);
  const auto& expected = std::get<p::Events>(*fixture.message);
  const std::vector<analysis::Event> events = {
      {284, analysis::EventKind::detached, 1, 0.0, "strand 2 detached completely"},
      {300, analysis::EventKind::correct_fraction, -1, -0.25, "correct fraction fell below 25%"},
  };
  CHECK(net::wire_events(events, two_strands(1, 2)) == expected);
  // The strand id is the topology's, not the index plus one.
  CHECK(net::wire_events(events, two_strands(7, 9)).events[0].strand == 9);
  CHECK(net::wire_events({}, two_strands(1, 2)).events.empty());
}
