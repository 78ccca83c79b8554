// Selections (issue 22 item 2): runs of nucleotides against a brute-force set, and `select` resolved.
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "synopset/playback/selection.hpp"

using namespace synopset::playback;
namespace p = synopset::protocol;

namespace {

std::set<std::int64_t> members(const NucleotideRuns& runs) {
  std::set<std::int64_t> out;
  for (const auto& r : runs)
    for (std::int64_t i = r.from; i < r.to; ++i) out.insert(i);
  return out;
}

bool is_canonical(const NucleotideRuns& runs) {
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (runs[k].to <= runs[k].from) return false;
    if (k > 0 && runs[k].from <= runs[k - 1].to) return false;
  }
  return true;
}

std::vector<std::int64_t> random_indices(std::mt19937& rng, int n, int below) {
  std::uniform_int_distribution<int> pick(0, below - 1);
  std::vector<std::int64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(pick(rng));
  return out;
}

/// Three strands: 1 = [0, 10), 2 = [10, 15) and [20, 25) (not contiguous), 3 = [15, 20); 25 nucleotides.
StrandMap three_strands() {
  return {25, {{{0, 10}}, {{10, 15}, {20, 25}}, {{15, 20}}}};
}

}  // namespace

TEST_CASE("runs of indices and their union and difference agree with a brute-force set",
          "[playback][selection]") {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 200; ++trial) {
    const auto xs = random_indices(rng, trial % 40, 60);
    const auto ys = random_indices(rng, (trial * 7) % 30, 60);
    const NucleotideRuns a = runs_of(xs), b = runs_of(ys);
    const std::set<std::int64_t> sa(xs.begin(), xs.end()), sb(ys.begin(), ys.end());
    INFO("trial " << trial);
    CHECK(is_canonical(a));
    CHECK(members(a) == sa);
    CHECK(count(a) == static_cast<std::int64_t>(sa.size()));
    std::set<std::int64_t> both = sa, only_a;
    both.insert(sb.begin(), sb.end());
    for (auto x : sa)
      if (!sb.count(x)) only_a.insert(x);
    const NucleotideRuns u = unite(a, b), d = subtract(a, b);
    CHECK(is_canonical(u));
    CHECK(members(u) == both);
    CHECK(is_canonical(d));
    CHECK(members(d) == only_a);
    CHECK(contains(u, a));
    CHECK(contains(a, d));
    CHECK(contains(a, b) == std::includes(sa.begin(), sa.end(), sb.begin(), sb.end()));
  }
  CHECK(runs_of({4, 2, 3, 3, 9}) == NucleotideRuns{{2, 5}, {9, 10}});
  CHECK(canonical({{8, 9}, {0, 3}, {3, 5}, {7, 7}, {2, 4}}) == NucleotideRuns{{0, 5}, {8, 9}});
  // A run of b that reaches across two runs of a cuts both.
  CHECK(subtract({{0, 4}, {6, 10}}, {{3, 7}}) == NucleotideRuns{{0, 3}, {7, 10}});
}

TEST_CASE("select sets and adds and removes strands and nucleotides", "[playback][selection]") {
  const StrandMap map = three_strands();
  auto apply = [&](const NucleotideRuns& current, p::Select m) {
    auto out = apply_select(current, m, map, 100);
    REQUIRE_FALSE(out.error);
    return out.runs;
  };
  const NucleotideRuns two = apply({}, p::Select{{2}, {}, p::SelectMode::set});
  CHECK(two == NucleotideRuns{{10, 15}, {20, 25}});
  CHECK(whole_strands(two, map) == std::vector<int>{2});
  // Adding strand 3 fills the gap: one run, both strands whole.
  const NucleotideRuns two_three = apply(two, p::Select{{3}, {}, p::SelectMode::add});
  CHECK(two_three == NucleotideRuns{{10, 25}});
  CHECK(whole_strands(two_three, map) == std::vector<int>{2, 3});
  // Removing one nucleotide of strand 3: strand 2 is still whole, 3 is not.
  const NucleotideRuns cut = apply(two_three, p::Select{{}, {17}, p::SelectMode::remove});
  CHECK(cut == NucleotideRuns{{10, 17}, {18, 25}});
  CHECK(whole_strands(cut, map) == std::vector<int>{2});
  // set replaces; set with nothing clears.
  CHECK(apply(cut, p::Select{{}, {0, 1, 2}, p::SelectMode::set}) == NucleotideRuns{{0, 3}});
  CHECK(apply(cut, p::Select{}).empty());
  CHECK(whole_strands({}, map).empty());
}

TEST_CASE("select refuses unknown strands and indices out of range and too many runs",
          "[playback][selection]") {
  const StrandMap map = three_strands();
  const NucleotideRuns current{{0, 2}};
  for (const p::Select& bad :
       {p::Select{{4}, {}, p::SelectMode::add}, p::Select{{0}, {}, p::SelectMode::set},
        p::Select{{}, {25}, p::SelectMode::add}, p::Select{{1}, {-1}, p::SelectMode::add}}) {
    const auto out = apply_select(current, bad, map, 100);
    REQUIRE(out.error);
    CHECK(out.error->code == "bad_selection");
    CHECK_FALSE(out.error->message.empty());
  }
  // Every other nucleotide: 13 runs, one more than allowed here.
  std::vector<std::int64_t> every_other;
  for (std::int64_t i = 0; i < 25; i += 2) every_other.push_back(i);
  const auto too_many = apply_select({}, p::Select{{}, every_other, p::SelectMode::set}, map, 12);
  REQUIRE(too_many.error);
  CHECK(too_many.error->code == "selection_too_large");
  CHECK_FALSE(apply_select({}, p::Select{{}, every_other, p::SelectMode::set}, map, 13).error);
}
