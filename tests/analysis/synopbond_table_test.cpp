// The SynopBond table: exact counts on the Snodin sample, cache reuse and validation, growth, queries.
#include <atomic>
#include <catch2/catch.hpp>
#include <fstream>
#include <mutex>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

const Dataset& snodin() {
  static const Dataset d = dataset("snodin-plane-37C");
  return d;
}

BondTableOptions options_in(const TempDir& tmp, int threads = 2) {
  BondTableOptions o;
  o.cache_dir = tmp.path();
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(threads);
  return o;
}

}  // namespace

TEST_CASE("snodin: per-strand bonded counts equal sim_10Frame.SynopBond", "[table][exact]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(snodin().topology);
  auto store = open_store(snodin().trajectory, top.size(), tmp.path());
  const Design design = load_design(snodin().dir / "sim_10Frame.dance", top);
  const auto truth = read_synopbond(snodin().dir / "sim_10Frame.SynopBond");
  REQUIRE(truth.size() == 10);
  for (int threads : {1, 2, 3}) {
    TempDir cache;
    SynopBondTable table(*store, top, design, options_in(cache, threads));
    table.run();
    REQUIRE(table.complete());
    REQUIRE(table.frames_done() == 10);
    StrandCounts c;
    for (std::size_t f = 0; f < 10; ++f) {
      REQUIRE(table.counts(f, c));
      INFO("threads " << threads << " frame " << f);
      CHECK(c.bonded == truth[f]);
      for (std::size_t s = 0; s < c.bonded.size(); ++s) {
        CHECK(c.correct[s] <= c.bonded[s]);
        CHECK(c.inter[s] <= c.bonded[s]);
      }
    }
  }
}

TEST_CASE("table counts equal per-frame analysis on every dataset", "[table]") {
  TempDir tmp;
  for (const auto& d : all_datasets()) {
    const tr::Topology top = tr::read_topology(d.topology);
    auto store = open_store(d.trajectory, top.size(), tmp.path());
    PairingSettings ps;
    ps.model = model_from_directory(d.dir).value_or(Model::oxdna2);
    const Design design = infer_design(*store, top, ps);
    BondTableOptions o = options_in(tmp);
    o.settings = ps;
    SynopBondTable table(*store, top, design, o);
    table.run();
    tr::Frame frame;
    StrandCounts c;
    for (std::size_t f = 0; f < store->frame_count(); f += 7) {
      store->read_frame(f, frame);
      const FrameBonds fb = analyse_frame(top, design, frame, static_cast<std::int64_t>(f), ps);
      REQUIRE(table.counts(f, c));
      INFO(d.name << " frame " << f);
      CHECK(c.bonded == fb.strands.bonded);
      CHECK(c.correct == fb.strands.correct);
      CHECK(c.inter == fb.strands.inter);
    }
  }
}

TEST_CASE("cache is reused, keyed by design and model, and rejected when the trajectory changed",
          "[table][cache]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(snodin().topology);
  const auto traj = tmp.path() / "traj.dat";
  std::filesystem::copy_file(snodin().trajectory, traj);
  auto store = open_store(traj, top.size(), tmp.path());
  const Design design = load_design(snodin().dir / "sim_10Frame.dance", top);
  std::filesystem::path cache_file;
  {
    SynopBondTable table(*store, top, design, options_in(tmp));
    CHECK(table.frames_from_cache() == 0);
    table.run();
    cache_file = table.cache_path();
  }
  REQUIRE(std::filesystem::exists(cache_file));
  CHECK(cache_file.parent_path() == tmp.path());
  {
    SynopBondTable table(*store, top, design, options_in(tmp));
    CHECK(table.frames_from_cache() == 10);
    CHECK(table.complete());
    StrandCounts c;
    REQUIRE(table.counts(9, c));
    CHECK(c.bonded == read_synopbond(snodin().dir / "sim_10Frame.SynopBond")[9]);
  }
  {  // another model: another key
    BondTableOptions o = options_in(tmp);
    o.settings.model = Model::oxdna1;
    SynopBondTable table(*store, top, design, o);
    CHECK(table.frames_from_cache() == 0);
    CHECK(table.cache_path() != cache_file);
  }
  {  // another design: another key
    Design other = design;
    other.partner.assign(top.size(), -1);
    SynopBondTable table(*store, top, other, options_in(tmp));
    CHECK(table.frames_from_cache() == 0);
  }
  {  // the last cached frame's text changes (same length): stale
    std::string text = read_text(traj);
    const auto starts = frame_starts(text);
    const std::size_t p = text.find('\n', text.find('\n', text.find('\n', starts[9]) + 1) + 1) + 1;
    text[p + 1] = text[p + 1] == '1' ? '2' : '1';
    std::ofstream(traj, std::ios::binary | std::ios::trunc) << text;
    auto changed = open_store(traj, top.size(), tmp.path());
    SynopBondTable table(*changed, top, design, options_in(tmp));
    CHECK(table.frames_from_cache() == 0);
  }
}

TEST_CASE("table extends incrementally when the trajectory grows", "[table][grow]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(snodin().topology);
  const std::string full = read_text(snodin().trajectory);
  const auto starts = frame_starts(full);
  REQUIRE(starts.size() == 10);
  const auto traj = tmp.path() / "growing.dat";
  std::ofstream(traj, std::ios::binary) << full.substr(0, starts[4]);
  auto store = open_store(traj, top.size(), tmp.path());
  REQUIRE(store->frame_count() == 4);
  const Design design = load_design(snodin().dir / "sim_10Frame.dance", top);
  const auto truth = read_synopbond(snodin().dir / "sim_10Frame.SynopBond");
  std::vector<BondProgress> reports;
  std::mutex m;
  BondTableOptions o = options_in(tmp);
  o.progress = [&](const BondProgress& p) {
    std::lock_guard l(m);
    reports.push_back(p);
  };
  {
    SynopBondTable table(*store, top, design, o);
    table.run();
    CHECK(table.frames_done() == 4);
    std::ofstream(traj, std::ios::binary | std::ios::app) << full.substr(starts[4], starts[7] - starts[4]);
    store->refresh();
    REQUIRE(store->frame_count() == 7);
    table.update();
    CHECK(table.frames_total() == 7);
    REQUIRE(table.wait(std::chrono::seconds(60)));
    StrandCounts c;
    for (std::size_t f = 0; f < 7; ++f) {
      REQUIRE(table.counts(f, c));
      CHECK(c.bonded == truth[f]);
    }
    CHECK(!table.frame_done(7));
  }
  {
    std::lock_guard l(m);
    REQUIRE(!reports.empty());
    CHECK(reports.back().complete);
    CHECK(reports.back().done == 7);
    CHECK(reports.back().fraction == 1.0);
  }
  // Reopened after more growth: the cached 7 frames are reused, only the tail is computed.
  std::ofstream(traj, std::ios::binary | std::ios::app) << full.substr(starts[7]);
  auto grown = open_store(traj, top.size(), tmp.path());
  SynopBondTable table(*grown, top, design, options_in(tmp));
  CHECK(table.frames_from_cache() == 7);
  CHECK(table.frames_done() == 7);
  table.run();
  StrandCounts c;
  REQUIRE(table.counts(9, c));
  CHECK(c.bonded == truth[9]);
}

TEST_CASE("range, columns and stats aggregate computed frames", "[table]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(snodin().topology);
  auto store = open_store(snodin().trajectory, top.size(), tmp.path());
  const Design design = load_design(snodin().dir / "sim_10Frame.dance", top);
  const auto truth = read_synopbond(snodin().dir / "sim_10Frame.SynopBond");
  SynopBondTable table(*store, top, design, options_in(tmp));
  table.run();
  const auto rows = table.range(0, 100, 1);
  REQUIRE(rows.size() == 10);
  for (std::size_t f = 0; f < 10; ++f) {
    CHECK(rows[f].frame_from == f);
    CHECK(rows[f].frame_to == f);
    CHECK(rows[f].min_bonded == truth[f]);
    CHECK(rows[f].max_bonded == truth[f]);
  }
  const auto buckets = table.range(2, 9, 3);  // [2,5) [5,8) [8,9)
  REQUIRE(buckets.size() == 3);
  CHECK(buckets[2].frame_from == 8);
  CHECK(buckets[2].frame_to == 8);
  CHECK(buckets[1].frames_counted == 3);
  for (std::size_t s = 0; s < top.strand_count(); ++s) {
    const double mean = (truth[5][s] + truth[6][s] + truth[7][s]) / 3.0;
    CHECK(buckets[1].mean_bonded[s] == Approx(mean));
    CHECK(buckets[1].min_bonded[s] == std::min({truth[5][s], truth[6][s], truth[7][s]}));
  }
  const auto cols = table.columns(0, 10, 4);
  REQUIRE(cols.size() == 4);
  CHECK(cols.front().frame_from == 0);
  CHECK(cols.back().frame_to == 9);
  std::size_t covered = 0;
  for (const auto& b : cols) covered += b.frames_counted;
  CHECK(covered == 10);
  const auto st = table.stats(0, 10);
  REQUIRE(st.size() == top.strand_count());
  std::uint32_t lo = 1000, hi = 0;
  for (const auto& row : truth) lo = std::min(lo, row[0]), hi = std::max(hi, row[0]);
  CHECK(st[0].max_fraction == Approx(hi / 384.0));
  CHECK(st[0].min_fraction == Approx(lo / 384.0));
  CHECK(lo == 372);  // the scaffold's count as the authors' .SynopBond has it
  for (const auto& s : st) CHECK(s.first_fully_detached == -1);  // every staple stays attached
  const BondCounts snap = table.snapshot();
  CHECK(snap.frames() == 10);
  CHECK(snap.bonded_at(3, 4) == truth[3][4]);
  CHECK(snap.designed == design.designed_per_strand(top));
}

TEST_CASE("an unreadable frame stops the table with the parse error", "[table]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(snodin().topology);
  std::string text = read_text(snodin().trajectory);
  const auto starts = frame_starts(text);
  const auto traj = tmp.path() / "bad.dat";
  std::ofstream(traj, std::ios::binary) << text;
  auto store = open_store(traj, top.size(), tmp.path());
  // Corrupt a row of frame 5 after indexing (same length): reading it now fails.
  const std::size_t row = text.find('\n', text.find('\n', text.find('\n', starts[5]) + 1) + 1) + 1;
  text[row] = 'x';
  std::ofstream(traj, std::ios::binary | std::ios::trunc) << text;
  BondTableOptions o = options_in(tmp, 1);
  o.use_cache = false;
  SynopBondTable table(*store, top, Design{}, o);
  CHECK_THROWS_WITH(table.run(), Catch::Contains("bad.dat"));
  CHECK(!table.complete());
  CHECK(!table.progress().error.empty());
}

TEST_CASE("a table stopped and destroyed while its batches wait on a busy budget", "[table]") {
  TempDir tmp;
  const tr::Topology top = tr::read_topology(snodin().topology);
  auto store = open_store(snodin().trajectory, top.size(), tmp.path());
  const Design design = load_design(snodin().dir / "sim_10Frame.dance", top);
  const auto truth = read_synopbond(snodin().dir / "sim_10Frame.SynopBond");
  BondTableOptions o = options_in(tmp, 1);
  o.use_cache = false;
  std::mutex gate;
  std::unique_lock closed(gate);
  o.budget->post([&gate] { std::lock_guard wait_for_open(gate); });  // holds the only worker
  {
    SynopBondTable early(*store, top, design, o);
    early.start();  // its batch is queued behind the gate
    early.stop();   // returns at once: nothing of it runs
    CHECK(early.frames_done() == 0);
    early.start();
  }  // destroyed with a batch still queued: it must find the table gone and do nothing
  closed.unlock();
  SynopBondTable table(*store, top, design, o);
  table.run();  // the same budget serves the next table
  StrandCounts c;
  for (std::size_t f = 0; f < 10; ++f) {
    REQUIRE(table.counts(f, c));
    CHECK(c.bonded == truth[f]);
  }
}
