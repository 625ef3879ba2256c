#include "bench/nn_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "rl/bf16_gemm.h"
#include "rl/gemm_rate.h"
#include "rl/ppo.h"

namespace mtac::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kObservationSize = 48;
constexpr int kActionSize = 12;
constexpr int kUpdateEnvs = 4096;
constexpr int kRolloutRobots = 1024;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the whole process (all threads), to tell a busy machine from a slow program.
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct NetResult {
  std::string net;
  std::string precision = "fp32";  // of the update's products (ppo.numerics.precision)
  int threads = 1;
  double act_ms = 0.0;          // one Ppo::Act step for 1024 robots
  double policy_mean_ms = 0.0;  // actor mean only, 1024 robots
  double update_s = 0.0;
  double update_cpu_s = 0.0;          // process CPU time of the update, all threads
  double update_samples_per_s = 0.0;  // rollout samples / update time
  double update_gflops = 0.0;
  double gemm_gflops = 0.0;
  double fraction_of_gemm = 0.0;
  double cpu_fraction_of_gemm = 0.0;  // both rates by process CPU time instead of wall time
  bool bit_identical_to_one_thread = true;
};

// The previous work's defaults (24 steps, 5 epochs, 4 minibatches) for the given hidden sizes,
// with enough work shards for `max_threads` threads (the default 2 for up to two).
rl::PpoConfig NetConfig(const std::vector<int>& hidden, int max_threads,
                        const std::string& precision) {
  rl::PpoConfig config;
  config.numerics.precision = precision;
  config.actor_hidden_dims = hidden;
  config.critic_hidden_dims = hidden;
  config.num_work_shards = std::max(config.num_work_shards, max_threads);
  return config;
}

// Fills the rollout with random observations, actions from the policy and random rewards.
void FillRollout(rl::Ppo& ppo, uint64_t seed) {
  rl::RolloutStorage& storage = ppo.storage();
  Rng rng = MakeRng(seed, "nn_bench_rollout");
  for (float& v : storage.observations) v = static_cast<float>(rng.Normal());
  for (float& v : storage.last_observations) v = static_cast<float>(rng.Normal());
  for (int t = 0; t < storage.num_steps(); ++t) ppo.Act(t);
  for (int64_t k = 0; k < storage.num_transitions(); ++k) {
    storage.rewards[k] = static_cast<float>(rng.Normal());
    storage.dones[k] = rng.Uniform01() < 0.02 ? 1 : 0;
  }
  ppo.ComputeReturns();
}

NetResult MeasureNet(const std::string& name, const std::vector<int>& hidden,
                     const std::string& precision, int threads, int max_threads,
                     std::vector<float>& params_after_update) {
  const rl::PpoConfig config = NetConfig(hidden, max_threads, precision);
  NetResult result;
  result.net = name;
  result.precision = precision;
  result.threads = threads;
  {
    rl::Ppo rollout(config, kRolloutRobots, kObservationSize, kActionSize, 1, threads);
    FillRollout(rollout, 1);
    std::vector<float> actions(static_cast<size_t>(kRolloutRobots) * kActionSize);
    const int steps = rollout.storage().num_steps();
    const int rounds = 4;
    auto start = Clock::now();
    for (int r = 0; r < rounds; ++r)
      for (int t = 0; t < steps; ++t) rollout.Act(t);
    result.act_ms = SecondsSince(start) * 1e3 / (rounds * steps);
    start = Clock::now();
    for (int r = 0; r < rounds * steps; ++r)
      rollout.ComputeActionMeans(rollout.storage().observation(0), kRolloutRobots, actions.data());
    result.policy_mean_ms = SecondsSince(start) * 1e3 / (rounds * steps);
  }
  rl::Ppo ppo(config, kUpdateEnvs, kObservationSize, kActionSize, 1, threads);
  FillRollout(ppo, 2);
  const auto start = Clock::now();
  const double cpu_start = ProcessCpuSeconds();
  ppo.Update();
  result.update_s = SecondsSince(start);
  result.update_cpu_s = ProcessCpuSeconds() - cpu_start;
  const double samples = static_cast<double>(ppo.storage().num_transitions());
  result.update_samples_per_s = samples / result.update_s;
  const double flops = (rl::MlpTrainingFlopsPerSample(ppo.model().actor().shape()) +
                        rl::MlpTrainingFlopsPerSample(ppo.model().critic().shape())) *
                       samples * config.num_learning_epochs;
  result.update_gflops = flops / result.update_s * 1e-9;
  const int rows = config.gradient_chunk_rows;
  const rl::GemmRate gemm = rl::MeasureMlpGemmRate(
      {ppo.model().actor().shape(), ppo.model().critic().shape()}, rows, threads, 1.0);
  result.gemm_gflops = gemm.gflops;
  result.fraction_of_gemm = result.update_gflops / gemm.gflops;
  result.cpu_fraction_of_gemm = flops / result.update_cpu_s * 1e-9 / gemm.gflops_per_cpu;
  params_after_update.assign(ppo.model().params(), ppo.model().params() + ppo.model().flat_size());
  return result;
}

void PrintTable(const std::vector<NetResult>& results) {
  std::printf(
      "mtac bench nn: obs %d, %d actions; rollout inference for %d robots; PPO update of "
      "%d envs x 24 steps = %d samples, 5 epochs x 4 minibatches\n",
      kObservationSize, kActionSize, kRolloutRobots, kUpdateEnvs, kUpdateEnvs * 24);
  std::printf("%-5s %5s %7s %7s %7s %8s %9s %9s %8s %9s %8s %8s %9s\n", "net", "prec", "threads",
              "act ms", "mean ms", "update s", "upd cpu s", "samples/s", "upd GF/s", "gemm GF/s",
              "fraction", "cpu frac", "identical");
  for (const NetResult& r : results)
    std::printf("%-5s %5s %7d %7.2f %7.2f %8.2f %9.2f %9.0f %8.1f %9.1f %8.2f %8.2f %9s\n",
                r.net.c_str(), r.precision.c_str(), r.threads, r.act_ms, r.policy_mean_ms,
                r.update_s, r.update_cpu_s, r.update_samples_per_s, r.update_gflops, r.gemm_gflops,
                r.fraction_of_gemm, r.cpu_fraction_of_gemm,
                r.bit_identical_to_one_thread ? "yes" : "NO");
  std::printf(
      "prec: the update's products (bf16: bfloat16 inputs, float32 accumulation; rollout "
      "inference is float32 in both); act: one rollout step (actor + critic + sampling); mean: "
      "actor mean only; fraction: update GF/s over the float32 gemm GF/s (wall time); cpu frac: "
      "the same by process CPU time, which other load "
      "on the machine does not inflate\n");
}

void PrintJson(const std::vector<NetResult>& results) {
  std::printf(
      "{\"benchmark\": \"nn\", \"observation_size\": %d, \"action_size\": %d, "
      "\"rollout_robots\": %d, \"update_samples\": %d, \"results\": [",
      kObservationSize, kActionSize, kRolloutRobots, kUpdateEnvs * 24);
  for (size_t i = 0; i < results.size(); ++i) {
    const NetResult& r = results[i];
    std::printf(
        "%s{\"net\": \"%s\", \"precision\": \"%s\", \"threads\": %d, \"act_ms\": %.4f, "
        "\"policy_mean_ms\": %.4f, "
        "\"update_s\": %.4f, \"update_cpu_s\": %.4f, \"update_samples_per_s\": %.1f, "
        "\"update_gflops\": %.2f, "
        "\"gemm_gflops\": %.2f, \"fraction_of_gemm\": %.4f, \"cpu_fraction_of_gemm\": %.4f, "
        "\"bit_identical_to_one_thread\": %s}",
        i ? ", " : "", r.net.c_str(), r.precision.c_str(), r.threads, r.act_ms, r.policy_mean_ms,
        r.update_s, r.update_cpu_s, r.update_samples_per_s, r.update_gflops, r.gemm_gflops,
        r.fraction_of_gemm, r.cpu_fraction_of_gemm,
        r.bit_identical_to_one_thread ? "true" : "false");
  }
  std::printf("]}\n");
}

}  // namespace

int RunNnBench(const NnBenchOptions& options) {
  ThrowUnless(options.threads >= 1, "bench nn: --threads must be at least 1");
  std::vector<NetResult> results;
  const std::vector<std::pair<std::string, std::vector<int>>> nets = {{"big", {512, 256, 128}},
                                                                      {"small", {128, 64, 32}}};
  std::vector<std::string> precisions = {"fp32"};
  if (rl::bf16::CpuSupported()) precisions.push_back("bf16");
  for (const auto& [name, hidden] : nets)
    for (const std::string& precision : precisions) {
      std::vector<float> one_thread_params, params;
      results.push_back(MeasureNet(name, hidden, precision, 1, options.threads, one_thread_params));
      if (options.threads > 1) {
        NetResult r = MeasureNet(name, hidden, precision, options.threads, options.threads, params);
        r.bit_identical_to_one_thread = params.size() == one_thread_params.size() &&
                                        std::memcmp(params.data(), one_thread_params.data(),
                                                    params.size() * sizeof(float)) == 0;
        results.push_back(r);
      }
    }
  if (options.json) {
    PrintJson(results);
  } else {
    PrintTable(results);
  }
  return 0;
}

}  // namespace mtac::bench
