// A dataset larger than its first index pass (issue 20 item 1): ready before its index is complete, its
// frames readable as the index reaches them, and in the end the same frames, design and SynopBond table
// as a dataset indexed whole; also while the file grows, and without recomputing the table.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>
#include <variant>

#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "temp_dir.hpp"

using namespace synopset;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kFrames = 300;

/// Holds the budget's only worker until released, so that nothing of a dataset's moves meanwhile.
class Gate {
 public:
  explicit Gate(parallel::ThreadBudget& budget) {
    budget.post([this] {
      std::unique_lock lock(mutex_);
      entered_ = true;
      cv_.notify_all();
      cv_.wait(lock, [this] { return open_; });
    });
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return entered_; });
  }
  ~Gate() { release(); }
  void release() {
    std::lock_guard lock(mutex_);
    open_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool entered_ = false, open_ = false;
};

struct Demo {
  testing::TempDir tmp;
  fs::path dir = tmp.path() / "demo";
  demo::DemoResult written;
  std::uint64_t frame_bytes = 0;  // about one frame
  Demo() {
    demo::DemoOptions d;
    d.nucleotides = 256;
    d.frames = kFrames;
    d.budget = std::make_shared<parallel::ThreadBudget>(1);
    written = demo::write_demo(dir, d);
    frame_bytes = written.trajectory_bytes / kFrames;
  }
  /// Served from its first few frames on, in steps of about two frames, by one worker and one reader.
  net::DatasetOptions progressive(const std::string& cache) const {
    net::DatasetOptions o;
    o.cache_dir = tmp.path() / cache;
    o.budget = std::make_shared<parallel::ThreadBudget>(1);
    o.reader = std::make_shared<parallel::ThreadBudget>(1);
    o.initial_index_bytes = 3 * frame_bytes;
    o.index_step_bytes = 2 * frame_bytes;
    return o;
  }
  /// Served as a dataset indexed whole.
  std::shared_ptr<net::Dataset> whole(net::DatasetFiles files) const {
    net::DatasetOptions o;
    o.cache_dir = tmp.path() / "whole-cache";
    o.budget = std::make_shared<parallel::ThreadBudget>(2);
    o.initial_index_bytes = 0;
    auto d = std::make_shared<net::Dataset>(std::move(files), o);
    d->start();
    REQUIRE(d->wait_ready(120s));
    REQUIRE(!d->progress().indexing);
    REQUIRE(d->table()->wait(120s));
    return d;
  }
};

/// The demo served progressively through `registry`, once ready.
std::shared_ptr<net::Dataset> serve_ready(const Demo& demo, const net::DatasetOptions& options,
                                          net::DatasetRegistry& registry) {
  auto d = std::make_shared<net::Dataset>(net::discover_dataset(demo.dir), options);
  registry.add(d);
  registry.start_all();
  REQUIRE(d->wait_ready(120s));
  return d;
}

void wait_indexed(const net::Dataset& d) {
  const auto until = std::chrono::steady_clock::now() + 120s;
  while (d.progress().indexing && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(5ms);
  REQUIRE(!d.progress().indexing);
}

net::HttpResponse get(net::DatasetRegistry& registry, const std::string& target) {
  net::Metrics metrics;
  net::ApiContext ctx{registry, metrics, {}};
  auto r = net::handle_request({"GET", target}, ctx);
  REQUIRE(std::holds_alternative<net::HttpResponse>(r));
  return std::get<net::HttpResponse>(r);
}

bool has_header(const net::HttpResponse& r, const std::string& name, const std::string& value) {
  for (const auto& [k, v] : r.headers)
    if (k == name && v == value) return true;
  return false;
}

/// Same frames (spans and steps) and the same SynopBond counts of every frame.
void check_same(const net::Dataset& a, const net::Dataset& b) {
  REQUIRE(a.frame_count() == b.frame_count());
  const auto sa = a.store(), sb = b.store();
  const auto ta = a.table(), tb = b.table();
  REQUIRE(ta->complete());
  REQUIRE(tb->complete());
  analysis::StrandCounts ca, cb;
  for (std::size_t f = 0; f < a.frame_count(); ++f) {
    INFO("frame " << f);
    REQUIRE(sa->frame_span(f).begin == sb->frame_span(f).begin);
    REQUIRE(sa->frame_span(f).end == sb->frame_span(f).end);
    REQUIRE(sa->step(f) == sb->step(f));
    REQUIRE(ta->counts(f, ca));
    REQUIRE(tb->counts(f, cb));
    REQUIRE(ca.bonded == cb.bonded);
    REQUIRE(ca.correct == cb.correct);
    REQUIRE(ca.inter == cb.inter);
  }
}

}  // namespace

TEST_CASE("a trajectory larger than its first index pass is served before it is indexed",
          "[net][progressive]") {
  Demo demo;
  const auto options = demo.progressive("cache");
  net::DatasetRegistry registry;
  auto d = serve_ready(demo, options, registry);
  const std::string frames = "/api/datasets/" + d->id() + "/frames/";
  const std::string last = std::to_string(kFrames - 1);
  analysis::SynopBondTable* table = nullptr;
  {
    Gate reading(*options.reader), gate(*options.budget);
    const auto p = d->progress();
    CHECK(p.phase == net::DatasetProgress::Phase::ready);
    CHECK(p.indexing);
    CHECK(d->frame_count() >= 1);
    CHECK(d->frame_count() < kFrames);
    CHECK(p.file_bytes == demo.written.trajectory_bytes);
    CHECK(p.index_bytes < p.file_bytes);
    // About the real count (the demo's frames differ in size by a few digits).
    CHECK(p.frames_expected >= kFrames * 9 / 10);
    CHECK(p.frames_expected <= kFrames * 11 / 10);
    CHECK(get(registry, frames + "0/bonds").status == 200);
    const auto later = get(registry, frames + last + "/bonds");
    CHECK(later.status == 503);
    CHECK(later.body.find("frame_not_indexed") != std::string::npos);
    CHECK(has_header(later, "Retry-After", "1"));
    CHECK(get(registry, frames + last + "/image").status == 503);
    table = d->table().get();
  }
  wait_indexed(*d);
  CHECK(d->frame_count() == kFrames);
  CHECK(d->progress().frames_expected == 0);
  CHECK(d->progress().index_fraction == 1.0);
  CHECK(d->design_source() == "pairs-file");
  // The table followed the index: the same table, never made anew.
  CHECK(d->table().get() == table);
  REQUIRE(d->table()->wait(120s));
  CHECK(get(registry, frames + last + "/bonds").status == 200);
  CHECK(get(registry, frames + std::to_string(kFrames) + "/bonds").status == 404);
  check_same(*d, *demo.whole(net::discover_dataset(demo.dir)));
}

TEST_CASE("a trajectory that grows while it is indexed ends with every frame", "[net][progressive]") {
  Demo demo;
  const fs::path traj = demo.written.trajectory;
  std::string text;
  {
    std::ifstream in(traj, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Served from its first 200 frames; the rest is appended while it is indexed.
  const std::size_t cut = text.find("t = ", text.size() / 3 * 2);
  REQUIRE(cut != std::string::npos);
  std::ofstream(traj, std::ios::binary | std::ios::trunc) << text.substr(0, cut);
  const auto options = demo.progressive("cache");
  auto d = std::make_shared<net::Dataset>(net::discover_dataset(demo.dir), options);
  d->start();
  REQUIRE(d->wait_ready(120s));
  std::atomic<bool> stop{false};
  std::thread refresher([&] {  // the server's refresh loop, much faster
    while (!stop) {
      d->refresh();
      std::this_thread::sleep_for(1ms);
    }
  });
  {
    Gate reading(*options.reader), gate(*options.budget);
    CHECK(d->progress().indexing);
    CHECK(d->refresh() == 0);  // the index steps take in what is appended meanwhile
    const std::size_t half = text.find("t = ", cut + (text.size() - cut) / 2);
    std::ofstream(traj, std::ios::binary | std::ios::app) << text.substr(cut, half - cut);
    reading.release();
    gate.release();
    std::this_thread::sleep_for(20ms);
    std::ofstream(traj, std::ios::binary | std::ios::app) << text.substr(half);
  }
  wait_indexed(*d);
  const auto until = std::chrono::steady_clock::now() + 120s;
  while (d->frame_count() < kFrames && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(5ms);
  stop = true;
  refresher.join();
  CHECK(d->frame_count() == kFrames);
  REQUIRE(d->table()->wait(120s));
  check_same(*d, *demo.whole(net::discover_dataset(demo.dir)));
}

TEST_CASE("a design inferred from the first frames is provisional until every frame is indexed",
          "[net][progressive]") {
  Demo demo;
  auto files = net::discover_dataset(demo.dir);
  files.design.clear();  // inferred (SPEC §2: the first and last 1 % of frames)
  const auto options = demo.progressive("cache");
  auto d = std::make_shared<net::Dataset>(files, options);
  d->start();
  REQUIRE(d->wait_ready(120s));
  {
    Gate reading(*options.reader), gate(*options.budget);
    CHECK(d->progress().indexing);
    CHECK(d->design_source().find("(provisional") != std::string::npos);
  }
  wait_indexed(*d);
  const auto whole = demo.whole(files);
  CHECK(d->design_source() == whole->design().source);
  CHECK(d->design().partner == whole->design().partner);
  CHECK(d->source()->scene_template().design_positions == whole->source()->scene_template().design_positions);
  REQUIRE(d->table()->wait(120s));
  check_same(*d, *whole);
}

// Issue 20 item 2: a cold file is read once. The steps that index the rest of the file wait on the disk on
// the reader, never on the budget's workers, which meanwhile compute the table of the frames indexed so
// far (from the page cache). With the budget's only worker held, the index still reaches the end.
TEST_CASE("the rest of a file is indexed on the reader while every worker of the budget is busy",
          "[net][progressive]") {
  Demo demo;
  const auto options = demo.progressive("cache");
  auto d = std::make_shared<net::Dataset>(net::discover_dataset(demo.dir), options);
  d->start();
  REQUIRE(d->wait_ready(120s));
  REQUIRE(d->frame_count() < kFrames);
  {
    Gate gate(*options.budget);
    const auto until = std::chrono::steady_clock::now() + 60s;
    while (d->frame_count() < kFrames && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(5ms);
    CHECK(d->frame_count() == kFrames);
    CHECK(options.budget->busy() == 1);  // only the gate ran on the budget meanwhile
  }
  wait_indexed(*d);
  REQUIRE(d->table()->wait(120s));
  check_same(*d, *demo.whole(net::discover_dataset(demo.dir)));
}

// While the rest of the file is indexed, a table that has counted every frame indexed so far is not the
// complete SynopBond table: progress, the stream's facts and REST say `complete: false` until the end.
TEST_CASE("the SynopBond table is not complete while the rest of the file is indexed", "[net][progressive]") {
  Demo demo;
  const auto options = demo.progressive("cache");
  net::DatasetRegistry registry;
  auto d = serve_ready(demo, options, registry);
  {
    Gate reading(*options.reader);  // no index step runs meanwhile
    REQUIRE(d->frame_count() < kFrames);
    REQUIRE(d->table()->wait(120s));  // every frame indexed so far is counted
    CHECK(d->table()->complete());
    CHECK(d->progress().indexing);
    CHECK_FALSE(d->progress().bonds.complete);
    CHECK_FALSE(d->bonds_complete());
    const std::string api = "/api/datasets/" + d->id();
    CHECK(get(registry, api + "/synopbond").body.find("\"complete\":false") != std::string::npos);
    CHECK(get(registry, api + "/events").body.find("\"complete\":false") != std::string::npos);
  }
  wait_indexed(*d);
  REQUIRE(d->table()->wait(120s));
  CHECK(d->progress().bonds.complete);
  CHECK(d->bonds_complete());
}
