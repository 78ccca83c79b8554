// The SynopBond table when its inputs go wrong (issue 14): a trajectory that shrinks or is rewritten
// under a table, and a damaged cache file.
#include <atomic>
#include <catch2/catch.hpp>
#include <condition_variable>
#include <cstring>
#include <fstream>
#include <functional>
#include <mutex>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "synopset/trajectory/hash.hpp"  // to forge a matching payload checksum
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

/// The Snodin sample copied into a temporary directory, with its topology and design.
struct Snodin {
  TempDir tmp;
  fs::path traj = tmp.path() / "traj.dat";
  std::string text = read_text(dataset("snodin-plane-37C").trajectory);
  std::vector<std::size_t> starts = frame_starts(text);
  tr::Topology top = tr::read_topology(dataset("snodin-plane-37C").topology);
  Design design = load_design(dataset("snodin-plane-37C").dir / "sim_10Frame.dance", top);
  Snodin() { std::ofstream(traj, std::ios::binary) << text; }
  BondTableOptions options(const fs::path& cache_dir) const {
    BondTableOptions o;
    o.cache_dir = cache_dir;
    o.budget = std::make_shared<synopset::parallel::ThreadBudget>(2);
    return o;
  }
  /// The same frames in reverse order: as many frames, other content.
  std::string reversed() const {
    std::string out;
    for (std::size_t k = starts.size(); k-- > 0;)
      out += text.substr(starts[k], (k + 1 < starts.size() ? starts[k + 1] : text.size()) - starts[k]);
    return out;
  }
};

}  // namespace

TEST_CASE("a table whose trajectory shrank is destroyed without throwing", "[table][faults]") {
  // Its cache could not be written while computing (the cache directory is a file), so the destructor
  // saves again, against a store that now has 3 frames: this used to throw "frame 9 out of range" from
  // the destructor (std::terminate).
  Snodin s;
  std::ofstream(s.tmp.path() / "not-a-dir") << "x";
  auto store = open_store(s.traj, s.top.size(), s.tmp.path());
  auto table =
      std::make_unique<SynopBondTable>(*store, s.top, s.design, s.options(s.tmp.path() / "not-a-dir"));
  table->run();
  std::ofstream(s.traj, std::ios::binary | std::ios::trunc) << s.text.substr(0, s.starts[3]);
  REQUIRE(store->refresh().reindexed);
  REQUIRE(store->frame_count() == 3);
  CHECK_NOTHROW(table.reset());
}

TEST_CASE("a table never files its counts against rewritten content", "[table][faults]") {
  Snodin s;
  const fs::path cache = s.tmp.path() / "cache";
  std::ofstream(cache) << "x";  // no cache while computing
  auto store = open_store(s.traj, s.top.size(), s.tmp.path());
  auto table = std::make_unique<SynopBondTable>(*store, s.top, s.design, s.options(cache));
  table->run();
  fs::remove(cache);  // writable from now on
  std::ofstream(s.traj, std::ios::binary | std::ios::trunc) << s.reversed();
  REQUIRE(store->refresh().reindexed);
  CHECK_NOTHROW(table.reset());  // used to save the old counts keyed by the new content's hashes
  SynopBondTable fresh(*store, s.top, s.design, s.options(cache));
  CHECK(fresh.frames_from_cache() == 0);
  fresh.run();
  StrandCounts c;
  REQUIRE(fresh.counts(0, c));
  CHECK(c.bonded == read_synopbond(dataset("snodin-plane-37C").dir / "sim_10Frame.SynopBond")[9]);
}

TEST_CASE("store->refresh calls before_reindex before the new index is in place", "[table][faults]") {
  Snodin s;
  auto store = open_store(s.traj, s.top.size(), s.tmp.path());
  std::ofstream(s.traj, std::ios::binary | std::ios::trunc) << s.text.substr(0, s.starts[4]);
  std::size_t frames_seen = 0;
  const auto gen = store->generation();
  const auto r = store->refresh([&] { frames_seen = store->frame_count(); });
  CHECK(r.reindexed);
  CHECK(frames_seen == 10);
  CHECK(store->frame_count() == 4);
  CHECK(store->generation() == gen + 1);
}

namespace {

/// Runs a table to completion (writing its cache), damages the cache file with `damage`, and opens
/// another table on it.
void check_damaged_cache(const std::function<void(std::string&)>& damage) {
  Snodin s;
  auto store = open_store(s.traj, s.top.size(), s.tmp.path());
  fs::path file;
  {
    SynopBondTable table(*store, s.top, s.design, s.options(s.tmp.path()));
    table.run();
    file = table.cache_path();
  }
  std::string bytes = read_text(file);
  damage(bytes);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  SynopBondTable table(*store, s.top, s.design, s.options(s.tmp.path()));
  CHECK(table.frames_from_cache() == 0);
  CHECK_THAT(table.cache_warning(), Catch::Contains(file.filename().string()) && Catch::Contains("damaged"));
  table.run();
  StrandCounts c;
  REQUIRE(table.counts(9, c));
  CHECK(c.bonded == read_synopbond(dataset("snodin-plane-37C").dir / "sim_10Frame.SynopBond")[9]);
  SynopBondTable again(*store, s.top, s.design, s.options(s.tmp.path()));
  CHECK(again.frames_from_cache() == 10);  // rebuilt
  CHECK(again.cache_warning().empty());
}

}  // namespace

TEST_CASE("a damaged SynopBond cache is rejected with a warning and rebuilt", "[table][faults][cache]") {
  // Version 4 (bond_cache.hpp): a 96-byte header, the checksum of the per-strand payload at 64, the
  // payload (3 x 10 frames x 13 strands, u16 on this sample) at 96, then the per-nucleotide chunk.
  constexpr std::size_t kChecksumAt = 64, kPayloadAt = 96, kPayloadEnd = kPayloadAt + 3 * 10 * 13 * 2;
  SECTION("a 2-byte edit of one count") {
    // Counts are u16 on this sample (narrow): 999 bonded on a 32-nt strand, at the last frame.
    check_damaged_cache([](std::string& b) {
      const std::uint16_t v = 999;
      std::memcpy(b.data() + kPayloadEnd - 2, &v, 2);
    });
  }
  SECTION("a 2-byte edit in the per-nucleotide store") {
    check_damaged_cache([](std::string& b) {
      const std::uint16_t v = 3;
      std::memcpy(b.data() + b.size() - 2, &v, 2);
    });
  }
  SECTION("a flipped bit inside the payload") {
    check_damaged_cache([](std::string& b) { b[b.size() / 2] ^= 1; });
  }
  SECTION("a count above its strand's length, the checksum made to match") {
    check_damaged_cache([](std::string& b) {
      const std::uint16_t v = 999;
      std::memcpy(b.data() + kPayloadEnd - 2, &v, 2);
      synopset::trajectory::Hasher h;
      h.bytes(b.data() + kPayloadAt, kPayloadEnd - kPayloadAt);
      const std::uint64_t sum = h.value();
      std::memcpy(b.data() + kChecksumAt, &sum, 8);
    });
  }
  SECTION("bytes appended") {
    check_damaged_cache([](std::string& b) { b += "xx"; });
  }
}

namespace {

/// `text` with the rows of nucleotides [first, last) of frame `frame` in reverse order: the same bytes
/// in another order, so the file keeps its size, its frame offsets and its steps.
std::string reverse_rows(const std::string& text, std::size_t frame, std::size_t first, std::size_t last) {
  std::size_t p = frame_starts(text).at(frame);
  for (int header = 0; header < 3; ++header) p = text.find('\n', p) + 1;
  std::vector<std::string> rows;
  std::size_t begin = p;
  for (std::size_t i = 0; i < last; ++i) {
    const std::size_t end = text.find('\n', p) + 1;
    if (i == first) begin = p;
    if (i >= first) rows.push_back(text.substr(p, end - p));
    p = end;
  }
  std::string out = text.substr(0, begin);
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) out += *it;
  return out + text.substr(p);
}

/// A one-shot latch for the hook below.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  void release() {
    std::lock_guard lock(mutex);
    open = true;
    cv.notify_all();
  }
  void wait() {
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return open; });
  }
};

}  // namespace

TEST_CASE("a cache saved after the file changed keeps the hashes of the frames counted", "[table][faults]") {
  // The race behind a flaky net test: a table counted frames, the file was rewritten in place (same
  // size, same steps), then the table saved its cache, hashing the frames as they were at save time, so
  // the old counts were filed under the new bytes and a new table loaded them.
  TempDir tmp;
  const fs::path src = synopset::test::fixtures("oxdna-runs/duplex20-melt");
  const fs::path traj = tmp.path() / "trajectory.dat";
  fs::copy_file(src / "trajectory.dat", traj);
  const std::string text = read_text(traj);
  const tr::Topology top = tr::read_topology(src / "generated.top");
  const std::string rewritten = reverse_rows(text, 31, 0, 20);  // strand 1 of frame 31, backwards
  REQUIRE(rewritten.size() == text.size());
  auto budget = std::make_shared<synopset::parallel::ThreadBudget>(1);
  Gate hooked, stopped;
  std::atomic<bool> once{false};
  BondTableOptions o;
  o.cache_dir = tmp.path() / "cache";
  o.budget = budget;
  o.occupancy_chunk_frames = 16;  // so that the first batch ends a chunk: a cache of 32 frames can be saved
  // The first progress report comes after the first batch (frames 0-31): rewrite the file there, and
  // hold the only worker until the table is stopped, so that no frame is counted after the rewrite.
  o.progress = [&](const BondProgress&) {
    if (once.exchange(true)) return;
    std::ofstream(traj, std::ios::binary | std::ios::trunc) << rewritten;
    budget->post([&] { stopped.wait(); });
    hooked.release();
  };
  auto store = open_store(traj, top.size(), tmp.path());
  auto table = std::make_unique<SynopBondTable>(*store, top, Design{}, o);
  table->start();
  hooked.wait();
  table->stop();
  stopped.release();
  REQUIRE(table->frames_done() == 32);
  StrandCounts before;
  REQUIRE(table->counts(31, before));
  table.reset();  // saves the counted prefix

  BondTableOptions plain;
  plain.cache_dir = tmp.path() / "cache";
  plain.budget = std::make_shared<synopset::parallel::ThreadBudget>(2);
  auto fresh_store = open_store(traj, top.size(), tmp.path() / "index2");
  SynopBondTable fresh(*fresh_store, top, Design{}, plain);
  fresh.run();
  BondTableOptions uncached = plain;
  uncached.use_cache = false;
  SynopBondTable truth(*fresh_store, top, Design{}, uncached);
  truth.run();
  StrandCounts got, want;
  REQUIRE(fresh.counts(31, got));
  REQUIRE(truth.counts(31, want));
  REQUIRE(want.bonded != before.bonded);  // the rewrite changed what frame 31 counts
  INFO("frames taken from the cache: " << fresh.frames_from_cache());
  CHECK(got.bonded == want.bonded);  // failed: the first 32 frames came from the cache, frame 31 stale
}
