// The learner's hot paths allocate nothing after construction: a whole RunIteration (policy
// forward for every step, environment step, GAE, 20 minibatch updates with their matrix
// products) is run under a counting malloc.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <string>
#include <vector>

#include "rl/bf16_gemm.h"
#include "rl/on_policy_runner.h"
#include "rl/tasks/point_mass_env.h"

// Every heap allocation of this test binary (operator new and Eigen's buffers both end in
// malloc) goes through here; glibc's own entry point does the work.
extern "C" void* __libc_malloc(size_t size);
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" void* malloc(size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}

namespace mtac::rl {
namespace {

// Counts the allocations made while it is alive.
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST_CASE("The counting malloc sees allocations", "[allocation]") {
  long allocations = 0;
  {
    AllocationCounter counter;
    void* volatile p = std::malloc(100);
    std::free(p);
    allocations = counter.count();
  }
  CHECK(allocations == 1);
}

TEST_CASE("A learning iteration allocates nothing after the first", "[allocation]") {
  PpoConfig config;
  config.actor_hidden_dims = {64, 64};
  config.critic_hidden_dims = {64, 64};
  config.gradient_chunk_rows = 128;  // several chunks per shard
  std::vector<std::string> precisions = {"fp32"};
  if (bf16::CpuSupported()) precisions.push_back("bf16");  // its packing buffers grow once
  for (const std::string& precision : precisions)
    for (int threads : {1, 2}) {
      config.numerics.precision = precision;
      PointMassEnv env(64, 2);
      OnPolicyRunner runner(config, env, 2, threads);
      runner.RunIteration();
      long allocations = 0;
      {
        AllocationCounter counter;
        runner.RunIteration();
        runner.RunIteration();
        allocations = counter.count();
      }
      INFO("threads " << threads << ", precision " << precision);
      CHECK(allocations == 0);
    }
}

}  // namespace
}  // namespace mtac::rl
