#include "synopset/parallel/thread_budget.hpp"

#include <algorithm>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace synopset::parallel {
namespace {

thread_local const ThreadBudget* current_budget = nullptr;

int resolve(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void lower_priority(int nice) {
#ifdef __linux__
  // Linux gives each thread its own nice value; best effort (a failure only leaves the priority as it is).
  if (nice > 0) ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), nice);
#else
  (void)nice;
#endif
}

}  // namespace

ThreadBudget::ThreadBudget(int threads, int nice) : threads_(resolve(threads)), nice_(nice) {}

ThreadBudget::~ThreadBudget() {
  std::vector<std::thread> workers;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    workers.swap(workers_);
  }
  cv_.notify_all();
  for (auto& w : workers) {
    if (w.get_id() == std::this_thread::get_id())
      w.detach();  // the last owner let go inside one of our tasks: this worker ends after it
    else
      w.join();
  }
}

void ThreadBudget::post(std::function<void()> task) {
  std::lock_guard lock(mutex_);
  queue_.push_back(std::move(task));
  if (queue_.size() > static_cast<std::size_t>(idle_) && workers_.size() < static_cast<std::size_t>(threads_))
    workers_.emplace_back([this] { worker_loop(); });
  else
    cv_.notify_one();
}

bool ThreadBudget::on_worker() const {
  return current_budget == this;
}

int ThreadBudget::busy() const {
  std::lock_guard lock(mutex_);
  return busy_;
}

int ThreadBudget::peak() const {
  std::lock_guard lock(mutex_);
  return peak_;
}

void ThreadBudget::worker_loop() {
  current_budget = this;
  lower_priority(nice_);
  std::unique_lock lock(mutex_);
  while (true) {
    ++idle_;
    cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    --idle_;
    if (queue_.empty()) return;  // stopping, and nothing left to run
    std::function<void()> task = std::move(queue_.front());
    queue_.pop_front();
    peak_ = std::max(peak_, ++busy_);
    lock.unlock();
    task();
    task = nullptr;  // what the task holds goes before the next one starts
    lock.lock();
    --busy_;
  }
}

std::shared_ptr<ThreadBudget> default_budget() {
  static const auto budget = std::make_shared<ThreadBudget>();
  return budget;
}

std::shared_ptr<ThreadBudget> default_reader() {
  static const auto reader = std::make_shared<ThreadBudget>(1, kBackgroundNice);
  return reader;
}

}  // namespace synopset::parallel
