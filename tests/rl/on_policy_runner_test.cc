// The learner on the built-in point-mass task: it learns, and training is a pure function of the
// seed, whatever the thread count.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "rl/on_policy_runner.h"
#include "rl/tasks/point_mass_env.h"

namespace mtac::rl {
namespace {

PpoConfig SmallConfig() {
  PpoConfig config;
  config.actor_hidden_dims = {32, 32};
  config.critic_hidden_dims = {32, 32};
  config.gradient_chunk_rows = 256;
  return config;
}

std::vector<float> Train(int iterations, int num_threads, uint64_t seed,
                         IterationStats* last = nullptr) {
  PointMassEnv env(64, seed);
  OnPolicyRunner runner(SmallConfig(), env, seed, num_threads);
  IterationStats stats;
  for (int i = 0; i < iterations; ++i) stats = runner.RunIteration();
  if (last) *last = stats;
  const ActorCritic& model = runner.ppo().model();
  return {model.params(), model.params() + model.flat_size()};
}

bool BitIdentical(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Mean return per environment of the deterministic policy (the action mean) over one episode
// length on fresh environments from `seed`.
double EvaluatePolicy(Ppo& ppo, uint64_t seed) {
  PointMassEnv env(64, seed);
  const int n = env.num_envs();
  std::vector<float> obs(n * PointMassEnv::kObservationSize),
      actions(n * PointMassEnv::kActionSize);
  std::vector<float> rewards(n);
  std::vector<uint8_t> dones(n), time_outs(n);
  env.GetObservations(obs);
  double total = 0.0;
  for (int t = 0; t < PointMassEnv::kEpisodeLength; ++t) {
    ppo.ComputeActionMeans(obs.data(), n, actions.data());
    env.Step(actions, {obs, rewards, dones, time_outs});
    for (float r : rewards) total += r;
  }
  return total / n;
}

TEST_CASE("PPO solves the point-mass task", "[runner]") {
  // An episode scores at most 50 (1 per step at the goal). The initial deterministic policy
  // scores about 8 here; the threshold 40 needs the goal reached within about ten steps and held.
  PointMassEnv env(64, 5);
  OnPolicyRunner runner(SmallConfig(), env, 5, 2);
  const double before = EvaluatePolicy(runner.ppo(), 1234);
  IterationStats stats;
  for (int i = 0; i < 100; ++i) stats = runner.RunIteration();
  const double after = EvaluatePolicy(runner.ppo(), 1234);
  CHECK(before < 15.0);
  CHECK(after > 40.0);
  CHECK(stats.iteration == 100);
  CHECK(stats.mean_episode_return > 38.0);
  CHECK(stats.mean_episode_length == 50.0);
  CHECK(stats.update.num_gradient_steps == 20);
  CHECK(stats.collection_time_s > 0.0);
  CHECK(stats.learning_time_s > 0.0);
}

TEST_CASE("Training is bit-identical for the same seed and any thread count", "[runner]") {
  const std::vector<float> a = Train(5, 1, 9);
  const std::vector<float> b = Train(5, 1, 9);
  const std::vector<float> c = Train(5, 2, 9);
  const std::vector<float> d = Train(5, 1, 10);
  CHECK(BitIdentical(a, b));
  CHECK(BitIdentical(a, c));
  CHECK(!BitIdentical(a, d));
}

}  // namespace
}  // namespace mtac::rl
