#pragma once
// A small persistent pool for fork-join loops over a fixed number of tasks. Task t always runs on
// thread t % num_threads (thread 0 is the caller), so each task's arithmetic is the same for any
// thread count; callers make results thread-count independent by giving every task its own
// output buffer and combining them in task order. Dispatch allocates nothing.

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace mtac {

class ThreadPool {
 public:
  // num_threads >= 1; num_threads - 1 worker threads are started.
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int num_threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls task(t) for t in [0, num_tasks) and returns when all are done; rethrows the first
  // exception a task threw.
  template <class Task>
  void ParallelFor(int num_tasks, Task&& task) {
    Run(
        num_tasks,
        [](void* context, int t) { (*static_cast<std::remove_reference_t<Task>*>(context))(t); },
        const_cast<void*>(static_cast<const void*>(&task)));
  }

 private:
  using TaskFunction = void (*)(void*, int);
  void Run(int num_tasks, TaskFunction function, void* context);
  void RunShare(int thread_index);
  void WorkerLoop(int thread_index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable finished_;
  long generation_ = 0;
  int busy_workers_ = 0;
  bool stopping_ = false;
  TaskFunction function_ = nullptr;
  void* context_ = nullptr;
  int num_tasks_ = 0;
  std::exception_ptr error_;
};

}  // namespace mtac
