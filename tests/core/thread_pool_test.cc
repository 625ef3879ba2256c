// The thread pool runs every task once, on thread t % num_threads, and rethrows task errors.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/thread_pool.h"

namespace mtac {
namespace {

TEST_CASE("ThreadPool runs each task exactly once and can be reused", "[thread_pool]") {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    CHECK(pool.num_threads() == threads);
    for (int round = 0; round < 50; ++round) {
      std::vector<int> counts(7, 0);
      std::vector<std::thread::id> ids(7);
      pool.ParallelFor(7, [&](int t) {
        ++counts[t];
        ids[t] = std::this_thread::get_id();
      });
      for (int c : counts) REQUIRE(c == 1);
      // Tasks t and t + num_threads share a thread; task 0 runs on the caller.
      CHECK(ids[0] == std::this_thread::get_id());
      for (int t = threads; t < 7; ++t) CHECK(ids[t] == ids[t - threads]);
      if (threads > 1) CHECK(ids[1] != ids[0]);
    }
  }
}

TEST_CASE("ThreadPool rethrows a task's exception on the caller", "[thread_pool]") {
  ThreadPool pool(2);
  REQUIRE_THROWS_WITH(pool.ParallelFor(4,
                                       [](int t) {
                                         if (t == 3) throw std::runtime_error("task 3 failed");
                                       }),
                      "task 3 failed");
  std::atomic<int> sum{0};
  pool.ParallelFor(4, [&](int t) { sum += t; });  // still usable afterwards
  CHECK(sum == 6);
}

}  // namespace
}  // namespace mtac
