// `pick` over a real WebSocket (issue 22): the answer names the nucleotide the stream image shows, with
// the strand, status, partner and E_HB that REST reports for it. Deadlines are generous; nothing is timed.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server_fixture.hpp"

using namespace synopset;
using namespace synopset::testing;
using namespace std::chrono_literals;
namespace p = synopset::protocol;
using nlohmann::json;

namespace {
constexpr auto kDeadline = 60s;

p::Picked pick(WsClient& c, double x, double y, std::optional<std::uint32_t> seq) {
  c.send(p::Pick{x, y, seq});
  auto answer = c.next<p::Picked>(kDeadline);
  REQUIRE(answer);
  CHECK(answer->x == x);
  CHECK(answer->y == y);
  return *answer;
}

json rest(const ServerFixture& f, const std::string& path) {
  const auto r = http_get(f.port(), "/api/datasets/" + f.dataset->id() + path);
  REQUIRE(r.status == 200);
  return json::parse(r.body);
}

/// Stream frames until one at `level_milli` (acknowledged); returns its header.
p::FrameHeader frame_at_level(WsClient& c, std::uint32_t level_milli) {
  std::optional<p::FrameHeader> h;
  do h = c.next_frame(kDeadline);
  while (h && h->level_milli != level_milli);
  REQUIRE(h);
  return *h;
}

/// The picked nucleotide agrees with REST: its strand and 5' position (/strands), base, status
/// (/frames/n/bonds), and its partner's pair and energy (/frames/n/pair).
void check_against_rest(const ServerFixture& f, const p::Picked& m) {
  const std::int64_t i = *m.nucleotide;
  bool found = false;
  const json strands = rest(f, "/strands");
  for (const auto& s : strands.at("strands")) {
    const auto& nts = s.at("nucleotides_5to3");
    for (std::size_t k = 0; k < nts.size(); ++k) {
      if (nts[k].get<std::int64_t>() != i) continue;
      found = true;
      CHECK(m.strand == s.at("id").get<std::int64_t>());
      CHECK(m.from_5p == static_cast<std::int64_t>(k));
      CHECK(m.base == s.at("sequence").get<std::string>().substr(k, 1));
    }
  }
  CHECK(found);
  const std::string frame = "/frames/" + std::to_string(m.frame);
  const json bonds = rest(f, frame + "/bonds");
  CHECK(m.status == bonds.at("status").at(static_cast<std::size_t>(i)).get<std::string>());
  if (!m.partner) {
    CHECK_FALSE(m.e_hb);
    for (const auto& pr : bonds.at("pairs")) CHECK((pr[0] != i && pr[1] != i));
    return;
  }
  const json pr = {std::min(i, *m.partner), std::max(i, *m.partner)};
  bool listed = false;
  for (const auto& q : bonds.at("pairs")) listed = listed || q == pr;
  CHECK(listed);
  const json pair = rest(f, frame + "/pair?i=" + std::to_string(i) + "&j=" + std::to_string(*m.partner));
  REQUIRE(m.e_hb);
  CHECK(*m.e_hb == Approx(pair.at("e_hb").get<double>()).margin(1e-12));
  if (m.status == "correct") CHECK(m.design_partner == m.partner);
}

}  // namespace

TEST_CASE(
    "pick over a WebSocket: the Progress Bar's part, nothing on the background, a nucleotide at level 6",
    "[net][session][gl][pick]") {
  ServerFixture f;
  auto c = f.connect("", 320, 200);
  const auto first = frame_at_level(*c, 1000);
  // Level 1: the middle of the image is the bar: a part's status, no nucleotide.
  const auto bar = pick(*c, 160, 100, std::nullopt);
  CHECK(bar.seq == first.sequence);
  CHECK(bar.frame == first.frame);
  CHECK_FALSE(bar.nucleotide);
  REQUIRE(bar.status);
  CHECK((*bar.status == "correct" || *bar.status == "single" || *bar.status == "unbonded" ||
         *bar.status == "incorrect"));
  const auto corner = pick(*c, 1, 1, first.sequence);
  CHECK_FALSE(corner.nucleotide);
  CHECK_FALSE(corner.status);

  c->send(p::Seek{150});
  c->send(p::Level{6.0, 0.0, p::Easing::linear});
  auto h = frame_at_level(*c, 6000);
  while (h.frame != 150) h = frame_at_level(*c, 6000);
  // Scan the middle of the image (the structure fills it): every nucleotide picked agrees with REST, and
  // some are paired (their partner's E_HB is checked too).
  int nucleotides = 0, paired = 0;
  for (int y = 40; y <= 160; y += 6)
    for (int x = 80; x <= 240; x += 6) {
      const auto m = pick(*c, x, y, h.sequence);
      CHECK(m.seq == h.sequence);
      CHECK(m.frame == 150);
      if (!m.nucleotide || nucleotides >= 40) continue;
      INFO(p::to_json(p::ServerMessage{m}));
      check_against_rest(f, m);
      ++nucleotides;
      paired += m.partner.has_value();
    }
  CHECK(nucleotides > 5);
  CHECK(paired > 0);

  // An image never sent cannot be picked.
  c->send(p::Pick{10, 10, 999999u});
  auto refused = c->next<p::Error>(kDeadline);
  REQUIRE(refused);
  CHECK(refused->code == "no_image");
}
