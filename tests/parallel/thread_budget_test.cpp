// The thread budget and parallel_for: serial results at any thread count, errors as a serial loop
// meets them, and never more tasks at once than the budget allows (counted, not timed).
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "synopset/parallel/thread_budget.hpp"

using synopset::parallel::parallel_for;
using synopset::parallel::ThreadBudget;

namespace {

// How many callers are inside at once, and the most there ever were.
struct HighWater {
  std::atomic<int> now{0}, most{0};
  void enter() {
    const int k = ++now;
    int m = most.load();
    while (k > m && !most.compare_exchange_weak(m, k)) {
    }
  }
  void leave() { --now; }
};

// Work that takes a while without sleeping, so that chunks overlap when threads allow it.
std::uint64_t churn(std::uint64_t x) {
  for (int i = 0; i < 20000; ++i) x = x * 6364136223846793005ull + 1442695040888963407ull;
  return x;
}

std::vector<std::uint64_t> squares(ThreadBudget& budget, std::size_t n, std::size_t grain) {
  std::vector<std::uint64_t> out(n, 0);
  parallel_for(budget, n, grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) out[i] = churn(i) ^ (i * i);
  });
  return out;
}

}  // namespace

TEST_CASE("parallel_for gives the serial result for 1, 2 and 7 threads", "[parallel]") {
  const std::size_t n = 1001;
  std::vector<std::uint64_t> serial(n);
  for (std::size_t i = 0; i < n; ++i) serial[i] = churn(i) ^ (i * i);
  for (int threads : {1, 2, 7})
    for (std::size_t grain : {std::size_t{0}, std::size_t{1}, std::size_t{13}, std::size_t{5000}}) {
      ThreadBudget budget(threads);
      INFO(threads << " threads, grain " << grain);
      CHECK(squares(budget, n, grain) == serial);
    }
}

TEST_CASE("parallel_for calls each chunk once with its bounds", "[parallel]") {
  ThreadBudget budget(3);
  std::vector<std::atomic<int>> calls(10);
  std::vector<std::pair<std::size_t, std::size_t>> seen(4);
  parallel_for(budget, 10, 3, [&](std::size_t b, std::size_t e) {
    seen[b / 3] = {b, e};
    for (std::size_t i = b; i < e; ++i) ++calls[i];
  });
  for (auto& c : calls) CHECK(c.load() == 1);
  CHECK(seen == std::vector<std::pair<std::size_t, std::size_t>>{{0, 3}, {3, 6}, {6, 9}, {9, 10}});
  parallel_for(budget, 0, 3, [&](std::size_t, std::size_t) { FAIL("no chunk for n = 0"); });
}

TEST_CASE("parallel_for rethrows the error a serial loop would meet first", "[parallel]") {
  for (int threads : {1, 2, 7}) {
    ThreadBudget budget(threads);
    INFO(threads << " threads");
    // Chunks 5, 40 and 90 fail; the later ones may well fail first in time.
    std::atomic<int> ran_after_90{0};
    try {
      parallel_for(budget, 100, 1, [&](std::size_t b, std::size_t) {
        if (b > 90) ++ran_after_90;
        churn(b);
        if (b == 5 || b == 40 || b == 90) throw std::runtime_error("chunk " + std::to_string(b));
      });
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "chunk 5");
    }
    // Once a chunk failed, no chunk after it starts (one thread: none at all after chunk 5).
    if (threads == 1) CHECK(ran_after_90.load() == 0);
    CHECK(squares(budget, 50, 3).size() == 50);  // the budget still works afterwards
  }
}

TEST_CASE("a budget of N never runs more than N tasks at once", "[parallel]") {
  for (int threads : {1, 2, 7}) {
    ThreadBudget budget(threads);
    HighWater hw;
    const auto body = [&](std::size_t, std::size_t) {
      hw.enter();
      churn(7);
      hw.leave();
    };
    // Several callers at once, outside the budget and on its workers (nested), as in the server.
    std::vector<std::future<void>> outside;
    for (int c = 0; c < 3; ++c)
      outside.push_back(std::async(std::launch::async, [&] { parallel_for(budget, 200, 1, body); }));
    std::vector<std::promise<void>> nested(3);
    for (auto& p : nested)
      budget.post([&] {
        parallel_for(budget, 200, 1, body);
        p.set_value();
      });
    for (auto& f : outside) f.get();
    for (auto& p : nested) p.get_future().get();
    INFO(threads << " threads");
    CHECK(hw.most.load() <= threads);
    CHECK(budget.peak() <= threads);
    // A nested task sets its promise just before it returns: its worker counts it busy a moment more.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (budget.busy() != 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    CHECK(budget.busy() == 0);
  }
}

TEST_CASE("parallel_for runs many chunks at once when the budget allows", "[parallel]") {
  // Each chunk waits until `threads` chunks are inside together: this returns only if they overlap.
  const int threads = 4;
  ThreadBudget budget(threads);
  std::atomic<int> inside{0};
  parallel_for(budget, threads, 1, [&](std::size_t, std::size_t) {
    ++inside;
    while (inside.load() < threads) std::this_thread::yield();
  });
  CHECK(budget.peak() == threads);
}

TEST_CASE("posted tasks all run, first in first out on one worker", "[parallel]") {
  std::vector<int> order;
  {
    ThreadBudget budget(1);
    std::promise<void> gate;
    auto opened = gate.get_future().share();
    budget.post([opened] { opened.wait(); });
    for (int i = 0; i < 5; ++i) budget.post([&order, i] { order.push_back(i); });
    gate.set_value();
  }  // the destructor runs what is queued
  CHECK(order == std::vector<int>{0, 1, 2, 3, 4});
}
