#include <algorithm>
#include <exception>
#include <limits>

#include "synopset/parallel/thread_budget.hpp"

namespace synopset::parallel {
namespace {

// One parallel_for call; helpers still queued when it returns find nothing left to do (hence shared).
struct Job {
  const std::function<void(std::size_t, std::size_t)>* fn = nullptr;  // the caller's: it outlives every call
  std::size_t n = 0, grain = 1, chunks = 0;
  std::mutex mutex;
  std::condition_variable cv;
  std::size_t next = 0;     // the next chunk to take
  std::size_t running = 0;  // chunks taken and not finished
  std::size_t first_error = std::numeric_limits<std::size_t>::max();
  std::exception_ptr error;

  bool settled() const { return running == 0 && (next >= chunks || next >= first_error); }

  bool take(std::size_t& k) {
    std::lock_guard lock(mutex);
    if (next >= chunks || next >= first_error) return false;
    k = next++;
    ++running;
    return true;
  }

  void finish(std::size_t k, std::exception_ptr e) {
    std::lock_guard lock(mutex);
    --running;
    if (e && k < first_error) {
      first_error = k;
      error = std::move(e);
    }
    if (settled()) cv.notify_all();
  }

  // Runs chunks until none is left; fn's exceptions are recorded, never thrown from here.
  void work() {
    for (std::size_t k = 0; take(k);) {
      std::exception_ptr e;
      try {
        (*fn)(k * grain, std::min(n, (k + 1) * grain));
      } catch (...) {
        e = std::current_exception();
      }
      finish(k, std::move(e));
    }
  }
};

}  // namespace

void parallel_for(ThreadBudget& budget, std::size_t n, std::size_t grain,
                  const std::function<void(std::size_t begin, std::size_t end)>& fn) {
  if (n == 0) return;
  auto job = std::make_shared<Job>();
  job->fn = &fn;
  job->n = n;
  job->grain = std::max<std::size_t>(grain, 1);
  job->chunks = (n + job->grain - 1) / job->grain;
  const bool inside = budget.on_worker();
  const std::size_t helpers = std::min<std::size_t>(
      job->chunks - (inside ? 1 : 0), static_cast<std::size_t>(budget.threads()) - (inside ? 1 : 0));
  for (std::size_t h = 0; h < helpers; ++h) budget.post([job] { job->work(); });
  if (inside) job->work();
  std::unique_lock lock(job->mutex);
  job->cv.wait(lock, [&] { return job->settled(); });
  if (job->error) std::rethrow_exception(job->error);
}

}  // namespace synopset::parallel
