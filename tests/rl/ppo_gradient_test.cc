// The gradient of the whole PPO minibatch loss (clipped surrogate, clipped value loss, entropy)
// as computed by the sharded, chunked update path, against central finite differences.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/rng.h"
#include "rl/ppo.h"

namespace mtac::rl {
namespace {

TEST_CASE("PPO loss gradient matches finite differences", "[ppo]") {
  PpoConfig config;
  config.num_steps_per_env = 4;
  config.num_mini_batches = 1;
  config.actor_hidden_dims = {8, 8};
  config.critic_hidden_dims = {8, 6};
  config.entropy_coef = 0.1;
  config.value_loss_coef = 0.5;
  config.init_noise_std = 0.8;
  config.num_work_shards = 2;
  config.gradient_chunk_rows = 5;  // several chunks per shard
  const int num_envs = 8, obs_size = 3, act_size = 2;
  Ppo ppo(config, num_envs, obs_size, act_size, 11, 1);
  RolloutStorage& storage = ppo.storage();
  Rng rng = MakeRng(3, "ppo_gradient_test");
  for (float& v : storage.observations) v = static_cast<float>(rng.Uniform(-1.5, 1.5));
  for (int t = 0; t < config.num_steps_per_env; ++t) ppo.Act(t);
  // Move the stored rollout away from the current policy so that every branch of both clipped
  // losses occurs, well away from the kinks: ratios 1, 0.55, 1.82 and 0.95, value changes
  // 0, -0.5, 0.5 and -0.1 against a clip of 0.2.
  const int64_t n = storage.num_transitions();
  const double log_prob_offsets[4] = {0.0, 0.6, -0.6, 0.05};
  const double value_offsets[4] = {0.0, 0.5, -0.5, 0.1};
  for (int64_t k = 0; k < n; ++k) {
    storage.log_probs[k] += static_cast<float>(log_prob_offsets[k % 4]);
    storage.values[k] += static_cast<float>(value_offsets[(k / 4) % 4]);
    storage.returns[k] = static_cast<float>(rng.Uniform(-1, 1));
    storage.advantages[k] = static_cast<float>(rng.Uniform(-1, 1));
  }
  std::vector<int64_t> indices(n);
  std::iota(indices.begin(), indices.end(), int64_t{0});
  std::reverse(indices.begin(), indices.end());  // gathered out of order

  ppo.ComputeMinibatchGradient(indices.data(), static_cast<int>(n));
  const std::vector<float> analytic(ppo.gradient(), ppo.gradient() + ppo.model().flat_size());
  float* params = ppo.model().params();
  int checked = 0;
  for (const ParameterTensor& tensor : ppo.model().tensors()) {
    for (size_t e = 0; e < tensor.size(); ++e) {
      const size_t i = tensor.offset + e;
      const float saved = params[i];
      const float plus = saved + 1e-3f, minus = saved - 1e-3f;
      params[i] = plus;
      const double loss_plus =
          ppo.ComputeMinibatchGradient(indices.data(), static_cast<int>(n)).Total(config);
      params[i] = minus;
      const double loss_minus =
          ppo.ComputeMinibatchGradient(indices.data(), static_cast<int>(n)).Total(config);
      params[i] = saved;
      const double numeric = (loss_plus - loss_minus) / (static_cast<double>(plus) - minus);
      INFO(tensor.name << "[" << e << "]");
      REQUIRE(analytic[i] == Approx(numeric).margin(3e-4).epsilon(1e-2));
      ++checked;
    }
  }
  CHECK(checked == 3 * 8 + 8 + 8 * 8 + 8 + 8 * 2 + 2 + 3 * 8 + 8 + 8 * 6 + 6 + 6 + 1 + 2);
}

}  // namespace
}  // namespace mtac::rl
