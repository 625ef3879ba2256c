#pragma once
// A fixed pool of worker threads that run one job per worker index and wait for all of them.
// The calling thread is worker 0; threads 1..n-1 sleep between jobs. Run() allocates nothing.

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace mtac::sim {

class ThreadPool {
 public:
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int num_threads() const { return num_threads_; }
  // Calls job(worker) for worker = 0 .. num_threads - 1 concurrently and returns when all are
  // done. `job` is any callable taking an int; it must outlive the call (it does: by reference).
  template <class Job>
  void Run(Job& job) {
    RunRaw([](void* ctx, int worker) { (*static_cast<Job*>(ctx))(worker); }, &job);
  }

 private:
  void RunRaw(void (*fn)(void*, int), void* ctx);
  void WorkerLoop(int worker);

  int num_threads_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  void (*fn_)(void*, int) = nullptr;
  void* ctx_ = nullptr;
};

}  // namespace mtac::sim
