// Events on constructed tables (SPEC §3).
#include <catch2/catch.hpp>

#include "synopset/analysis/events.hpp"

using namespace synopset::analysis;

namespace {

// Two strands of 40 nucleotides, all designed; per frame (bonded0, bonded1), correct = bonded, inter =
// bonded (every pair is between the strands).
BondCounts table_of(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& rows) {
  BondCounts c;
  c.strands = 2;
  c.strand_lengths = {40, 40};
  c.designed = {40, 40};
  for (std::size_t f = 0; f < rows.size(); ++f) {
    std::vector<std::uint32_t> b = {rows[f].first, rows[f].second};
    c.push_frame(static_cast<std::int64_t>(f * 100), b, b, b);
  }
  return c;
}

std::vector<Event> of_kind(const std::vector<Event>& all, EventKind k) {
  std::vector<Event> out;
  for (const auto& e : all)
    if (e.kind == k) out.push_back(e);
  return out;
}

}  // namespace

TEST_CASE("a sharp drop gives one bond_change event at its steepest frame", "[events]") {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> rows;
  for (int f = 0; f < 50; ++f) rows.push_back({30, 30});
  for (int f = 50; f < 100; ++f) rows.push_back({f == 50 ? 25u : f == 51 ? 12u : 10u, 30});  // 30 -> 10
  const auto ev = of_kind(find_events(table_of(rows)), EventKind::bond_change);
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].frame == 51);
  CHECK(ev[0].strand == 0);
  CHECK(ev[0].value == -20);
  CHECK(ev[0].text == "strand 1 lost 20 bonds");
}

TEST_CASE("noise and slow drifts give no bond_change", "[events]") {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> rows;
  for (int f = 0; f < 400; ++f)
    rows.push_back({30u + (f % 3), 40u - static_cast<std::uint32_t>(f / 20)});  // -1 per 20 frames
  CHECK(of_kind(find_events(table_of(rows)), EventKind::bond_change).empty());
}

TEST_CASE("detached needs the strand to stay without inter-strand pairs", "[events]") {
  BondCounts c;
  c.strands = 1;
  c.strand_lengths = {32};
  c.designed = {32};
  // inter: 5 for 10 frames, 0 for 3 (a flicker), 5 for 10, then 0 to the end.
  std::vector<std::uint32_t> inter;
  for (int f = 0; f < 10; ++f) inter.push_back(5);
  for (int f = 0; f < 3; ++f) inter.push_back(0);
  for (int f = 0; f < 10; ++f) inter.push_back(5);
  for (int f = 0; f < 5; ++f) inter.push_back(0);
  for (std::size_t f = 0; f < inter.size(); ++f)
    c.push_frame(static_cast<std::int64_t>(f), {inter[f]}, {0}, {inter[f]});
  EventSettings s;
  s.detach_hold = 4;
  const auto ev = of_kind(find_events(c, s), EventKind::detached);
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].frame == 23);  // reaches the end while detached, shorter than the hold: still reported
  CHECK(ev[0].text == "strand 1 detached");
  s.detach_hold = 3;
  CHECK(of_kind(find_events(c, s), EventKind::detached).size() == 2);
}

TEST_CASE("design_reached: the first frame a strand is fully correct, once", "[events]") {
  const auto ev = of_kind(find_events(table_of({{10, 39}, {20, 40}, {40, 39}, {39, 40}, {40, 40}})),
                          EventKind::design_reached);
  REQUIRE(ev.size() == 2);
  CHECK(ev[0].frame == 1);
  CHECK(ev[0].strand == 1);
  CHECK(ev[1].frame == 2);
  CHECK(ev[1].strand == 0);
}

TEST_CASE("correct fraction crossings with hysteresis, both directions", "[events]") {
  // correct fraction = (b0 + b1) / 80
  const auto ev = of_kind(find_events(table_of({{0, 0},       // 0
                                                {10, 10},     // 25 % reached
                                                {10, 9},      // 23.75 %: below 25 % but within 2 % -> nothing
                                                {10, 8},      // 22.5 %: fell below 25 %
                                                {30, 30},     // 75 %: rose to 25, 50, 75
                                                {40, 40}})),  // 100 %
                          EventKind::correct_fraction);
  std::vector<std::pair<std::int64_t, double>> got;
  for (const auto& e : ev) got.emplace_back(e.frame, e.value);
  const std::vector<std::pair<std::int64_t, double>> expected = {{1, 0.25}, {3, -0.25}, {4, 0.25},
                                                                 {4, 0.5},  {4, 0.75},  {5, 1.0}};
  CHECK(got == expected);
  CHECK(ev.back().text == "correct fraction rose to 100 %");
  CHECK(ev[1].text == "correct fraction fell below 25 %");
  for (const auto& e : ev) CHECK(e.strand == -1);
}

TEST_CASE("events are sorted by frame, a start above a level is not a crossing", "[events]") {
  const auto ev = find_events(table_of({{40, 40},
                                        {40, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40},
                                        {0, 40}}));
  for (std::size_t k = 1; k < ev.size(); ++k) CHECK(ev[k - 1].frame <= ev[k].frame);
  for (const auto& e : ev) CHECK(e.frame > 0);
  CHECK(of_kind(ev, EventKind::detached).size() == 1);
  CHECK(of_kind(ev, EventKind::bond_change).size() == 1);
  CHECK(to_string(EventKind::correct_fraction) == "correct_fraction");
}
