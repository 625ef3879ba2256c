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

TEST_CASE("PPO solves the point-mass task", "[runner]") {
  // Random actions (the initial policy) score about RANDOM per 50-step episode; reaching and
  // holding the goal scores up to about 45.
  PointMassEnv env(64, 5);
  OnPolicyRunner runner(SmallConfig(), env, 5, 2);
  const IterationStats first = runner.RunIteration();
  IterationStats stats;
  for (int i = 1; i < 150; ++i) {
    stats = runner.RunIteration();
    if (i % 10 == 0)
      WARN("it " << stats.iteration << " ret " << stats.mean_episode_return << " len "
                 << stats.mean_episode_length << " std " << stats.mean_action_std << " lr "
                 << stats.update.learning_rate << " kl " << stats.update.mean_kl << " vl "
                 << stats.update.mean_value_loss);
  }
  CHECK(stats.iteration == 150);
  CHECK(stats.mean_episode_return > 30.0);
  CHECK(first.mean_episode_return < 20.0);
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
