#include "core/thread_pool.h"

#include "core/error.h"

namespace mtac {

ThreadPool::ThreadPool(int num_threads) {
  ThrowUnless(num_threads >= 1, "the number of threads must be at least 1");
  for (int i = 1; i < num_threads; ++i) workers_.emplace_back([this, i] { WorkerLoop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& worker : workers_) worker.join();
}

void ThreadPool::RunShare(int thread_index) {
  try {
    for (int t = thread_index; t < num_tasks_; t += num_threads()) function_(context_, t);
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void ThreadPool::Run(int num_tasks, TaskFunction function, void* context) {
  if (workers_.empty() || num_tasks <= 1) {
    for (int t = 0; t < num_tasks; ++t) function(context, t);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    function_ = function;
    context_ = context;
    num_tasks_ = num_tasks;
    error_ = nullptr;
    busy_workers_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  RunShare(0);
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [this] { return busy_workers_ == 0; });
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::WorkerLoop(int thread_index) {
  long seen = 0;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    RunShare(thread_index);
    {
      std::lock_guard lock(mutex_);
      --busy_workers_;
    }
    finished_.notify_one();
  }
}

}  // namespace mtac
