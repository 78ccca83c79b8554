// Comparing runs on one clock (REST `compare`), on constructed tables.
#include <catch2/catch.hpp>

#include "synopset/analysis/comparison.hpp"
#include "synopset/analysis/events.hpp"

using namespace synopset::analysis;

namespace {

// One strand of 10 nucleotides, 20 designed; frame f at steps[f] with bonded[f] and correct[f].
BondCounts run_of(const std::vector<std::int64_t>& steps, const std::vector<std::uint32_t>& bonded,
                  const std::vector<std::uint32_t>& correct) {
  BondCounts c;
  c.strands = 1;
  c.strand_lengths = {10};
  c.designed = {20};
  for (std::size_t f = 0; f < steps.size(); ++f) c.push_frame(steps[f], {bonded[f]}, {correct[f]}, {0});
  return c;
}

BondCounts ramp(std::size_t frames, std::int64_t interval) {
  std::vector<std::int64_t> steps;
  std::vector<std::uint32_t> b;
  for (std::size_t f = 0; f < frames; ++f) steps.push_back(std::int64_t(f) * interval), b.push_back(f);
  return run_of(steps, b, b);
}

// A run whose correct counts (of 20 designed) are `correct`, one frame every 10 steps from step 10.
BondCounts correct_series(const std::vector<std::uint32_t>& correct) {
  std::vector<std::int64_t> steps;
  for (std::size_t f = 0; f < correct.size(); ++f) steps.push_back(10 + 10 * std::int64_t(f));
  return run_of(steps, std::vector<std::uint32_t>(correct.size(), 0), correct);
}

}  // namespace

TEST_CASE("by step, buckets slice the first run's steps and hold each run's frames inside them",
          "[compare]") {
  const auto a = ramp(10, 100);                                                        // steps 0 .. 900
  const auto b = run_of({0, 300, 600, 900, 1200}, {10, 9, 8, 7, 6}, {0, 0, 0, 0, 0});  // past the end
  const auto c = compare_runs({&a, &b}, CompareClock::step, 5);
  CHECK(c.clock_from == 0.0);
  CHECK(c.clock_to == 900.0);
  REQUIRE(c.buckets.size() == 5);
  const double edges[] = {0, 180, 360, 540, 720, 900};
  for (std::size_t k = 0; k < 5; ++k) {
    CHECK(c.buckets[k].clock_from == edges[k]);
    CHECK(c.buckets[k].clock_to == edges[k + 1]);
  }
  // a: steps 0, 100 | 200, 300 | 400, 500 | 600, 700 | 800, 900 (the last bucket is closed).
  for (std::size_t k = 0; k < 5; ++k) {
    const auto& r = c.buckets[k].runs[0];
    CHECK(r.frame_from == 2 * k);
    CHECK(r.frame_to == 2 * k + 2);
    CHECK(r.frames == 2);
    CHECK(r.bonded == std::vector<double>{(2.0 * k + 0.5) / 10});
    CHECK(r.correct == r.bonded);
  }
  // b: 0 | 300 | none | 600 | 900; step 1200 lies past the span.
  const std::size_t b_frames[] = {1, 1, 0, 1, 1}, b_from[] = {0, 1, 0, 2, 3};
  for (std::size_t k = 0; k < 5; ++k) {
    const auto& r = c.buckets[k].runs[1];
    CHECK(r.frames == b_frames[k]);
    if (r.frames) CHECK(r.frame_from == b_from[k]);
  }
  CHECK(c.buckets[2].runs[1].bonded.empty());
  CHECK(c.buckets[2].diff[0].empty());
  CHECK(c.buckets[0].diff[0] == std::vector<double>{1.0 - 0.05});
  CHECK(c.buckets[4].diff[0] == std::vector<double>{0.7 - 0.85});
}

TEST_CASE("by fraction, every run spans the whole clock", "[compare]") {
  const auto a = ramp(10, 100);
  const auto b = run_of({1000, 1300, 1600, 1900, 2200}, {0, 1, 2, 3, 4}, {0, 0, 0, 0, 0});
  const auto c = compare_runs({&a, &b}, CompareClock::fraction, 4);
  CHECK(c.clock_from == 0.0);
  CHECK(c.clock_to == 1.0);
  REQUIRE(c.buckets.size() == 4);
  // b's fractions: 0, .25, .5, .75, 1 -> one frame each in the first three buckets, two in the last.
  const std::size_t from[] = {0, 1, 2, 3}, to[] = {1, 2, 3, 5};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(c.buckets[k].runs[1].frame_from == from[k]);
    CHECK(c.buckets[k].runs[1].frame_to == to[k]);
  }
  CHECK(c.buckets[3].runs[1].bonded == std::vector<double>{0.35});
  // a's fractions f/9: [0, .25) holds frames 0-2, [.75, 1] frames 7-9.
  CHECK(c.buckets[0].runs[0].frame_to == 3);
  CHECK(c.buckets[3].runs[0].frame_from == 7);
  CHECK(clock_value(CompareClock::fraction, 5, 5, 5) == 0.0);
}

TEST_CASE("a run of one frame is one bucket", "[compare]") {
  const auto a = ramp(1, 100);
  const auto c = compare_runs({&a}, CompareClock::step, 100);
  REQUIRE(c.buckets.size() == 1);
  CHECK(c.buckets[0].runs[0].frames == 1);
  CHECK(c.buckets[0].diff.empty());
}

TEST_CASE("assembly milestones are the first steps reaching 25, 50 and 75 percent", "[compare]") {
  // correct fraction 0, .2, .25, .6, .5, .8 (of 20 designed)
  const auto m = find_milestones(correct_series({0, 4, 5, 12, 10, 16}));
  CHECK(m.direction == RunDirection::assembly);
  CHECK(m.steps[0] == 30);
  CHECK(m.steps[1] == 40);
  CHECK(m.steps[2] == 60);
  // Never reaching 75 %: null.
  const auto partial = find_milestones(correct_series({0, 12, 11}));
  CHECK(partial.steps[1] == 20);
  CHECK_FALSE(partial.steps[2].has_value());
}

TEST_CASE("disassembly milestones are the first steps falling below", "[compare]") {
  // 1, .8, .7, .8, .4, .2: below 75 % at step 30 (the rise back does not count), below 50 % at 50.
  const auto m = find_milestones(correct_series({20, 16, 14, 16, 8, 4}));
  CHECK(m.direction == RunDirection::disassembly);
  CHECK(m.steps[2] == 30);
  CHECK(m.steps[1] == 50);
  CHECK(m.steps[0] == 60);
  // Exactly 75 % has not fallen below it.
  CHECK(find_milestones(correct_series({20, 15, 15, 14})).steps[2] == 40);
}

TEST_CASE("flat runs and runs without design partners have no milestones", "[compare]") {
  const auto flat = find_milestones(correct_series({2, 18, 2}));
  CHECK(flat.direction == RunDirection::flat);
  for (const auto& s : flat.steps) CHECK_FALSE(s.has_value());
  auto undesigned = correct_series({0, 0, 0});
  undesigned.designed = {0};
  CHECK(find_milestones(undesigned).direction == RunDirection::flat);
}

TEST_CASE("milestones and events read the same correct fraction", "[compare]") {
  // Three strands with unequal designs: the fraction is over nucleotides, not a mean of strands.
  BondCounts c;
  c.strands = 3;
  c.strand_lengths = {10, 30, 60};
  c.designed = {10, 30, 40};
  const std::vector<std::vector<std::uint32_t>> rows = {{0, 0, 0},    {10, 5, 0},   {10, 10, 0}, {10, 30, 0},
                                                        {10, 30, 20}, {10, 30, 20}, {10, 30, 40}};
  for (std::size_t f = 0; f < rows.size(); ++f) c.push_frame(std::int64_t(f) * 7, rows[f], rows[f], rows[f]);
  CHECK(c.correct_fraction_at(2) == 0.25);  // 20 of 80, while the strands' mean is (1 + 1/3 + 0) / 3
  const auto m = find_milestones(c);
  for (const auto& e : find_events(c)) {
    if (e.kind != EventKind::correct_fraction || e.value < 0 || e.value > 0.8) continue;
    const auto k = static_cast<std::size_t>(e.value * 4) - 1;  // 25 -> 0, 50 -> 1, 75 -> 2
    INFO(e.text);
    CHECK(m.steps[k] == c.steps[e.frame]);
  }
  CHECK(m.steps[0] == 14);
  CHECK(m.steps[1] == 21);
  CHECK(m.steps[2] == 28);
}

TEST_CASE("in lockstep a run shows its last frame at or before the master's clock", "[compare]") {
  const std::vector<std::int64_t> steps = {1000, 1300, 1600, 1900, 2200};
  const auto step_of = [&](std::size_t f) { return steps[f]; };
  // By step: the largest step <= the master's; before the run begins its first frame; past it the last.
  const std::pair<double, std::size_t> by_step[] = {{0, 0},    {1000, 0}, {1299, 0}, {1300, 1},
                                                    {2199, 3}, {2200, 4}, {9e9, 4}};
  for (const auto& [master, frame] : by_step) {
    INFO(master);
    CHECK(lockstep_frame(CompareClock::step, master, steps.size(), step_of) == frame);
  }
  // By fraction: a master half-way through shows the frame half-way through.
  CHECK(lockstep_frame(CompareClock::fraction, 0.5, steps.size(), step_of) == 2);
  CHECK(lockstep_frame(CompareClock::fraction, 0.49, steps.size(), step_of) == 1);
  CHECK(lockstep_frame(CompareClock::fraction, 1.0, steps.size(), step_of) == 4);
  // A master frame's own clock maps back to that frame.
  for (std::size_t f = 0; f < steps.size(); ++f)
    CHECK(lockstep_frame(CompareClock::fraction, clock_value(CompareClock::fraction, steps[f], 1000, 2200),
                         steps.size(), step_of) == f);
  CHECK(lockstep_frame(CompareClock::step, 5, 1, step_of) == 0);
}

TEST_CASE("clock names", "[compare]") {
  CHECK(parse_compare_clock("step") == CompareClock::step);
  CHECK(parse_compare_clock("fraction") == CompareClock::fraction);
  CHECK_FALSE(parse_compare_clock("frame").has_value());
  CHECK(to_string(CompareClock::fraction) == "fraction");
  CHECK(to_string(RunDirection::disassembly) == "disassembly");
}
