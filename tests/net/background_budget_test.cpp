// `serve --threads 2` with two datasets loading at once: all their background work (loading, indexing,
// SynopBond) shares one budget of 2 workers, seen in /metrics; the tables equal a one-thread computation.
#include <catch2/catch.hpp>

#include <dirent.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <variant>

#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "temp_dir.hpp"

using namespace synopset;
using namespace std::chrono_literals;

namespace {

// Threads of this process now (/proc/self/task entries).
int process_threads() {
  int n = 0;
  if (DIR* d = ::opendir("/proc/self/task")) {
    while (const dirent* e = ::readdir(d))
      if (e->d_name[0] != '.') ++n;
    ::closedir(d);
  }
  return n;
}

std::string metric_line(const std::string& text, const std::string& name) {
  const auto at = text.find("\n" + name + " ");
  if (at == std::string::npos) return "";
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

}  // namespace

TEST_CASE("two datasets loading at once share one budget of 2 background workers", "[net][budget]") {
  testing::TempDir tmp;
  for (const char* name : {"a", "b"}) {
    demo::DemoOptions d;
    d.nucleotides = 256;
    d.frames = 400;
    d.seed = name[0] == 'a' ? 1 : 2;
    d.budget = std::make_shared<parallel::ThreadBudget>(1);
    demo::write_demo(tmp.path() / name, d);
  }
  const int before = process_threads();
  net::DatasetOptions o;
  o.cache_dir = tmp.path() / "cache";
  o.budget = std::make_shared<parallel::ThreadBudget>(2);
  net::DatasetRegistry registry;
  for (const char* name : {"a", "b"}) registry.add(net::open_dataset(tmp.path() / name, o));
  // The most threads the process had while the datasets loaded (the sampler itself apart).
  std::atomic<bool> done{false};
  std::atomic<int> most{0};
  std::thread sampler([&] {
    while (!done) {
      most = std::max(most.load(), process_threads() - 1);
      std::this_thread::sleep_for(1ms);
    }
  });
  registry.start_all();
  for (const auto& d : registry.all()) {
    REQUIRE(d->wait_ready(120s));
    REQUIRE(d->table()->wait(120s));
  }
  done = true;
  sampler.join();
  // A table's wait() returns once its last batch has counted its frames; the worker that ran the batch
  // leaves busy() only after the task returns. Idle means busy() reaches 0 soon after, not at once.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (o.budget->busy() != 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(1ms);
  CHECK(o.budget->peak() == 2);  // both workers were used, and never more
  CHECK(most.load() <= before + 2);
  CHECK(process_threads() <= before + 2);  // no worker of its own left to either dataset
  // /metrics reports the shared budget once.
  net::Metrics metrics;
  net::ApiContext ctx{registry, metrics, {}};
  const auto r = net::handle_request({"GET", "/metrics"}, ctx);
  REQUIRE(std::holds_alternative<net::HttpResponse>(r));
  const std::string text = std::get<net::HttpResponse>(r).body;
  CHECK(metric_line(text, "synopset_background_workers") == "synopset_background_workers 2");
  CHECK(metric_line(text, "synopset_background_workers_peak") == "synopset_background_workers_peak 2");
  CHECK(metric_line(text, "synopset_background_workers_busy") == "synopset_background_workers_busy 0");
  // What they computed while sharing equals each table computed alone on one thread.
  for (const auto& d : registry.all()) {
    analysis::BondTableOptions bo;
    bo.settings = d->settings();
    bo.use_cache = false;
    bo.budget = std::make_shared<parallel::ThreadBudget>(1);
    analysis::SynopBondTable alone(*d->store(), d->topology(), d->design(), bo);
    alone.run();
    const auto shared = d->table()->snapshot(), serial = alone.snapshot();
    INFO("dataset " << d->id());
    CHECK(shared.steps == serial.steps);
    CHECK(shared.bonded == serial.bonded);
    CHECK(shared.correct == serial.correct);
    CHECK(shared.inter == serial.inter);
  }
}
