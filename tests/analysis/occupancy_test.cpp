// Occupancy over any range (issue 22 item 4): the per-nucleotide store of the SynopBond table against
// brute-force counts over oxDNA's own pair lists, ranges across chunk borders, the cache round trip, and a
// synthetic nucleotide with two partners.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>

#include "occupancy_store.hpp"
#include "synopset/analysis/design.hpp"
#include "synopset/analysis/occupancy.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

constexpr std::size_t kAll = static_cast<std::size_t>(-1);

/// Per frame and nucleotide: 0 not bonded, 1 correct, 2 incorrect; and the partner it is incorrect with.
struct Truth {
  std::vector<std::vector<int>> state;
  std::vector<std::vector<std::int32_t>> wrong;
};

/// The duplex's design, i <-> 39 - i.
Design duplex_design(const tr::Topology& top) {
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  for (std::int32_t i = 0; i < 20; ++i) pairs.emplace_back(i, 39 - i);
  return design_from_pairs(top, pairs, "duplex");
}

/// From oxDNA's pair energies alone: a nucleotide is bonded when in a pair below -0.1, its partner is
/// its lowest-energy one, correct when that is its design partner.
Truth brute_force(const fs::path& energies, const Design& design, std::size_t n) {
  Truth t;
  for (const auto& frame : read_hb_energies(energies)) {
    std::vector<double> best(n, 0.0);
    std::vector<std::int32_t> partner(n, -1);
    for (const auto& [ij, e] : frame) {
      if (!(e < kHbCut)) continue;
      for (const auto& [a, b] : {ij, std::make_pair(ij.second, ij.first)})
        if (partner[a] < 0 || e < best[a]) {
          partner[a] = b;
          best[a] = e;
        }
    }
    t.state.emplace_back(n, 0);
    t.wrong.emplace_back(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      if (partner[i] < 0) continue;
      const bool correct = partner[i] == design.partner[i];
      t.state.back()[i] = correct ? 1 : 2;
      if (!correct) t.wrong.back()[i] = partner[i];
    }
  }
  return t;
}

void check_range(const OccupancyCounts& got, const Truth& t, std::size_t from, std::size_t to) {
  INFO("frames [" << from << ", " << to << ")");
  REQUIRE(got.correct.size() == t.state[0].size());
  for (std::size_t i = 0; i < got.correct.size(); ++i) {
    std::uint32_t correct = 0, incorrect = 0;
    for (std::size_t f = from; f < to; ++f) {
      correct += t.state[f][i] == 1;
      incorrect += t.state[f][i] == 2;
    }
    INFO("nucleotide " << i);
    CHECK(got.correct[i] == correct);
    CHECK(got.incorrect[i] == incorrect);
  }
}

std::vector<std::int32_t> most_frequent_wrong(const Truth& t, std::size_t from, std::size_t to) {
  std::vector<std::int32_t> out(t.state[0].size(), -1);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::map<std::int32_t, int> n;
    for (std::size_t f = from; f < to; ++f)
      if (t.wrong[f][i] >= 0) ++n[t.wrong[f][i]];
    int best = 0;
    for (const auto& [j, k] : n)  // ascending j: the lowest index wins a tie
      if (k > best) best = k, out[i] = j;
  }
  return out;
}

BondTableOptions chunked(const fs::path& cache, std::size_t chunk_frames) {
  BondTableOptions o;
  o.cache_dir = cache;
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(2);
  o.occupancy_chunk_frames = chunk_frames;
  return o;
}

}  // namespace

TEST_CASE("duplex20-melt: occupancy over any range equals a count over oxDNA's pair energies",
          "[occupancy][exact]") {
  const Dataset d = dataset("duplex20-melt");  // 500 frames, misbonds in frames 198-355
  TempDir tmp;
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  const Design design = duplex_design(top);
  const Truth truth = brute_force(d.dir / "hb_energy_pairs.txt", design, top.size());
  REQUIRE(truth.state.size() == store->frame_count());
  const std::vector<std::pair<std::size_t, std::size_t>> ranges = {
      {0, 500},  {0, 1},   {499, 500}, {63, 65},   {10, 20},
      {60, 200}, {1, 499}, {190, 360}, {256, 320}, {64, 128}};
  std::size_t most_read = 0;
  {
    SynopBondTable table(*store, top, design, chunked(tmp.path(), 64));
    table.run();
    for (const auto& [from, to] : ranges) {
      const auto got = table.occupancy(from, to, kAll);
      REQUIRE(got);
      check_range(*got, truth, from, to);
      most_read = std::max(most_read, got->frames_read);
    }
    // Saved chunks are read from the cache file: only the last one (frames 448-499, to be filled on
    // when the run grows) stays in memory.
    CHECK(table.occupancy_chunks_in_memory() == 1);
    CHECK_FALSE(table.occupancy(1, 500, 0));  // would read frame 0, to take it from chunk 0
    CHECK(table.occupancy(0, 500, 0));        // whole chunks only: 7 of 64 frames and the last of 52
    CHECK(table.occupancy(64, 448, 0));
    CHECK_THROWS_AS(table.occupancy(5, 5, kAll), std::out_of_range);
    CHECK_THROWS_AS(table.occupancy(0, 501, kAll), std::out_of_range);
  }
  CHECK(most_read <= 2 * 32);  // at most half a chunk at each end
  // The misbonds' partners, read again over the range.
  WrongPartners wrong(top.size());
  synopset::parallel::ThreadBudget budget(2);
  check_range(count_occupancy(*store, top, design, {}, 190, 360, budget, &wrong), truth, 190, 360);
  const auto partners = wrong.most_frequent();
  CHECK(partners == most_frequent_wrong(truth, 190, 360));
  CHECK(partners[12] == 26);  // 12-26 in frames 198 and 199
  // Another table reads the chunks from the cache file it finds.
  SynopBondTable again(*store, top, design, chunked(tmp.path(), 64));
  CHECK(again.frames_from_cache() == 500);
  CHECK(again.complete());
  for (const auto& [from, to] : ranges) check_range(*again.occupancy(from, to, kAll), truth, from, to);
  CHECK(again.occupancy_chunks_in_memory() == 1);
  // Without a cache every chunk stays in memory.
  BondTableOptions uncached = chunked(tmp.path(), 64);
  uncached.use_cache = false;
  SynopBondTable memory(*store, top, design, uncached);
  memory.run();
  CHECK(memory.occupancy_chunks_in_memory() == 8);
  check_range(*memory.occupancy(60, 200, kAll), truth, 60, 200);
  // A cache of another chunk size is not read.
  SynopBondTable other(*store, top, design, chunked(tmp.path(), 100));
  CHECK(other.frames_from_cache() == 0);
}

TEST_CASE("every range of a short run across chunks of 7 frames, computed and cached", "[occupancy]") {
  // The committed trimmed copy (60 frames): always there.
  const fs::path dir = synopset::test::fixtures("oxdna-runs/duplex20-melt");
  TempDir tmp;
  const tr::Topology top = tr::read_topology(dir / "generated.top");
  auto store = open_store(dir / "trajectory.dat", top.size(), tmp.path());
  const Design design = duplex_design(top);
  const Truth truth = brute_force(dir / "hb_energy_pairs.txt", design, top.size());
  for (int pass = 0; pass < 2; ++pass) {  // computed, then loaded from the cache
    SynopBondTable table(*store, top, design, chunked(tmp.path(), 7));
    if (pass == 1) REQUIRE(table.frames_from_cache() == 60);
    table.run();
    for (std::size_t from = 0; from < 60; from += 3)
      for (std::size_t to = from + 1; to <= 60; to += 2) {
        const auto got = table.occupancy(from, to, kAll);
        REQUIRE(got);
        CHECK(got->frames_read <= 2 * 3);
        check_range(*got, truth, from, to);
      }
  }
}

TEST_CASE("a nucleotide with two partners: counts and its most frequent wrong partner", "[occupancy]") {
  // Strands A C | G T | A C; designed 0-3 and 1-2; 4 and 5 have no design partner. Nucleotide 0 pairs
  // with its design partner 3 and with 4 or 5; its status follows the lowest-energy one.
  TempDir tmp;
  std::ofstream(tmp.path() / "six.top")
      << "6 3\n1 A -1 1\n1 C 0 -1\n2 G -1 3\n2 T 2 -1\n3 A -1 5\n3 C 4 -1\n";
  const tr::Topology top = tr::read_topology(tmp.path() / "six.top");
  const Design design = design_from_pairs(top, {{0, 3}, {1, 2}}, "test");
  const std::vector<std::vector<Pair>> frames = {
      {{0, 3, -0.5}, {1, 2, -0.4}},  // all correct
      {{0, 3, -0.3}, {0, 5, -0.6}},  // 0 prefers 5: incorrect; 3 still correct; 5 single_bonded
      {{0, 5, -0.6}},                // 0 incorrect with 5, 3 unbonded
      {{0, 4, -0.7}, {0, 5, -0.2}},  // 0 incorrect with 4 (the lower energy)
      {{0, 3, -0.8}, {0, 5, -0.2}},  // 0 correct again: its lowest-energy partner is 3
  };
  std::vector<std::uint32_t> correct(6, 0), incorrect(6, 0);
  WrongPartners wrong(6);
  std::vector<Status> status;
  std::vector<std::int32_t> partner;
  detail::OccupancyStore store(6, 2);  // chunks of 2 frames: [0, 2), [2, 4), [4, 5)
  for (std::size_t f = 0; f < frames.size(); ++f) {
    compute_status_into(top, design, frames[f], status, partner);
    add_occupancy(status, correct.data(), incorrect.data());
    wrong.add(status, partner);
    store.add(f, status);
  }
  CHECK(correct == std::vector<std::uint32_t>{2, 1, 1, 3, 0, 0});
  CHECK(incorrect == std::vector<std::uint32_t>{3, 0, 0, 0, 1, 4});
  CHECK(wrong.most_frequent() == std::vector<std::int32_t>{5, -1, -1, -1, 0, 0});
  const Occupancy f = occupancy_fractions({0, 5, correct, incorrect, 0});
  CHECK(f.bonded[0] == Approx(1.0));
  CHECK(f.correct[0] == Approx(0.4));
  CHECK(f.incorrect[5] == Approx(0.8));
  // The chunked store gives the same for every range, reading only what its chunks cannot give.
  CHECK(store.exact_prefix(5) == 5);
  for (std::size_t from = 0; from < 5; ++from)
    for (std::size_t to = from + 1; to <= 5; ++to) {
      std::size_t read = 0;
      const auto got = detail::range_occupancy(store, 5, from, to, kAll, [&](std::size_t a, std::size_t b) {
        OccupancyCounts c{a, b, std::vector<std::uint32_t>(6, 0), std::vector<std::uint32_t>(6, 0), b - a};
        for (std::size_t k = a; k < b; ++k) {
          compute_status_into(top, design, frames[k], status, partner);
          add_occupancy(status, c.correct.data(), c.incorrect.data());
        }
        read += b - a;
        return c;
      });
      REQUIRE(got);
      std::vector<std::uint32_t> want_c(6, 0), want_i(6, 0);
      for (std::size_t k = from; k < to; ++k) {
        compute_status_into(top, design, frames[k], status, partner);
        add_occupancy(status, want_c.data(), want_i.data());
      }
      INFO("[" << from << ", " << to << ")");
      CHECK(got->correct == want_c);
      CHECK(got->incorrect == want_i);
      CHECK(read == got->frames_read);
      CHECK(read <= 2);
    }
}
