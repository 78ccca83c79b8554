// `select` and `filter` over a real WebSocket (issue 22 item 2): the controller's selection reaches every
// member in `state` and is drawn; watchers and hostile selections are refused with a code, the server
// keeps serving. Deadlines are generous; nothing is timed.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server_fixture.hpp"

using namespace synopset::testing;
namespace p = synopset::protocol;

namespace {
constexpr std::chrono::seconds kDeadline{60};

/// The next `state` that `pred` accepts.
template <typename Pred>
std::optional<p::State> state_where(WsClient& c, Pred pred) {
  auto r = c.read_until(
      [&](const Received& m) {
        auto s = m.message();
        return s && std::holds_alternative<p::State>(*s) && pred(std::get<p::State>(*s));
      },
      kDeadline);
  if (!r) return std::nullopt;
  return std::get<p::State>(*r->message());
}

std::string error_code(WsClient& c) {
  auto e = c.next<p::Error>(kDeadline);
  REQUIRE(e);
  return e->code;
}

}  // namespace

TEST_CASE(
    "select and filter over a WebSocket: every member hears them and watchers and hostile selections are "
    "refused",
    "[net][session][gl][select]") {
  ServerFixture f;
  auto a = f.connect("lab");
  REQUIRE(a->next_frame(kDeadline));
  auto b = f.connect("lab");
  REQUIRE(b->next_frame(kDeadline));
  const auto strands =
      nlohmann::json::parse(http_get(f.port(), "/api/datasets/" + f.dataset->id() + "/strands").body);
  const auto first = strands.at("strands").at(0).at("length").get<std::int64_t>();

  a->send(p::Select{{1}, {}, p::SelectMode::set});
  for (WsClient* c : {a.get(), b.get()}) {
    const auto s = state_where(*c, [](const p::State& s) { return s.selection.count > 0; });
    REQUIRE(s);
    CHECK(s->selection.count == first);
    CHECK(s->selection.strands == std::vector<int>{1});
  }
  REQUIRE(a->next_frame(kDeadline));  // the selection is drawn

  // A watcher is refused as for any control message.
  b->send(p::Select{{2}, {}, p::SelectMode::add});
  CHECK(error_code(*b) == "not_controller");
  b->send(p::Filter{{"correct"}});
  CHECK(error_code(*b) == "not_controller");
  // Strands and nucleotides the dataset does not have; more entries than one message may hold.
  a->send(p::Select{{99999}, {}, p::SelectMode::add});
  CHECK(error_code(*a) == "bad_selection");
  a->send(p::Select{{}, {static_cast<std::int64_t>(f.dataset->topology().size())}, p::SelectMode::add});
  CHECK(error_code(*a) == "bad_selection");
  std::string huge = R"({"type":"select","nucleotides":[0)";
  for (std::size_t i = 0; i < p::limits::kMaxSelectItems; ++i) huge += ",1";
  a->send_text(huge + "]}");
  CHECK(error_code(*a) == "bad_message");
  a->send_text(R"({"type":"filter","statuses":["bonded"]})");
  CHECK(error_code(*a) == "bad_message");

  // The selection is as it was; a filter reaches everyone; the server still draws.
  a->send(p::Filter{{"correct", "unbonded"}});
  for (WsClient* c : {a.get(), b.get()}) {
    const auto s = state_where(*c, [](const p::State& s) { return !s.filter.empty(); });
    REQUIRE(s);
    CHECK(s->filter == std::vector<std::string>{"correct", "unbonded"});
    CHECK(s->selection.count == first);
  }
  REQUIRE(a->next_frame(kDeadline));
}
