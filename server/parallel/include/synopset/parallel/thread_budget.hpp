#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace synopset::parallel {

/// A fixed number of worker threads shared by everyone who holds the budget: all background work of a
/// command, or of a whole server across its datasets, runs as tasks on them, so a budget of N never runs
/// more than N tasks at once. Tasks start first in, first out; workers are started as work arrives (up to
/// N) and then wait for more. Every member is thread-safe.
class ThreadBudget {
 public:
  /// At most `threads` workers (0 or less: one per core). `nice` > 0 lowers the workers' scheduling
  /// priority by that much (Linux: per-thread nice), so that threads outside the budget (rendering,
  /// network) are served first when the cores are busy.
  explicit ThreadBudget(int threads = 0, int nice = 0);
  /// Runs the tasks still queued, then joins the workers.
  ~ThreadBudget();
  ThreadBudget(const ThreadBudget&) = delete;
  ThreadBudget& operator=(const ThreadBudget&) = delete;

  /// The most tasks that run at once.
  int threads() const { return threads_; }
  /// Queues `task` for a worker. Like a std::thread's function, a task must not let an exception out
  /// (one that does terminates the program).
  void post(std::function<void()> task);
  /// True when called on one of this budget's workers.
  bool on_worker() const;
  /// Tasks running now.
  int busy() const;
  /// The most tasks that ever ran at once.
  int peak() const;

 private:
  void worker_loop();
  const int threads_;
  const int nice_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> queue_;
  std::vector<std::thread> workers_;
  int idle_ = 0, busy_ = 0, peak_ = 0;
  bool stopping_ = false;
};

/// The `nice` of a server's background budget (`serve`, bench_server): loading, indexing and the
/// SynopBond table yield the cores to seeks and renders.
inline constexpr int kBackgroundNice = 10;

/// The budget used where a caller names none: one per process, one worker per core.
std::shared_ptr<ThreadBudget> default_budget();

/// The budget of reading that waits on the disk more than it computes (a server indexing the rest of a
/// large file, step by step): one worker per process at kBackgroundNice, apart from the budgets that
/// compute, so that a cold read never holds a worker of the SynopBond table (issue 20 item 2).
std::shared_ptr<ThreadBudget> default_reader();

/// Calls fn(begin, end) once for each chunk [k·grain, min(n, (k+1)·grain)) of [0, n) (grain 0 counts as
/// 1), on up to budget.threads() of the budget's workers, and returns when they are done. What fn writes
/// per index therefore does not depend on the number of threads. Chunks are taken in increasing order;
/// once one throws, no chunk after it starts, and the exception of the lowest chunk that threw is rethrown,
/// which is the one a serial loop would meet first (throwing is also how fn cancels the rest). Called on
/// a worker of `budget`, the caller works through chunks itself (it already holds its place) and waits
/// only for chunks that other workers started; called on any other thread it only waits. So nested calls
/// cannot deadlock and the budget's limit holds either way.
void parallel_for(ThreadBudget& budget, std::size_t n, std::size_t grain,
                  const std::function<void(std::size_t begin, std::size_t end)>& fn);

}  // namespace synopset::parallel
