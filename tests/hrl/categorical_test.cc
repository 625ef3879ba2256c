// The categorical selector's policy: sampling frequencies, log-probabilities, and the gradient of
// its whole PPO minibatch loss against central finite differences.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/rng.h"
#include "hrl/categorical_policy.h"
#include "hrl/categorical_ppo_update.h"
#include "rl/ppo.h"

using namespace mtac;
using namespace mtac::hrl;

TEST_CASE("Categorical draws follow softmax(logits)", "[hrl][categorical]") {
  const float logits[] = {0.0f, std::log(2.0f), std::log(5.0f)};  // p = 1/8, 2/8, 5/8
  double log_p[3];
  LogSoftmax(logits, log_p);
  CHECK(std::exp(log_p[0]) == Approx(0.125));
  CHECK(std::exp(log_p[2]) == Approx(0.625));
  Rng rng = MakeRng(5, "categorical_test");
  int counts[3] = {0, 0, 0};
  for (int n = 0; n < 20000; ++n) ++counts[SampleCategorical(logits, rng)];
  CHECK(counts[0] / 20000.0 == Approx(0.125).margin(0.01));
  CHECK(counts[1] / 20000.0 == Approx(0.25).margin(0.01));
  CHECK(counts[2] / 20000.0 == Approx(0.625).margin(0.01));
  // log pi([0, 1, 0, u]) = log p_1 + log N(u; mu, s^2).
  const float out[] = {0.0f, std::log(2.0f), std::log(5.0f), 0.5f};
  const float action[] = {0.0f, 1.0f, 0.0f, 1.5f};
  const float std[] = {1.0f, 1.0f, 1.0f, 2.0f};
  CHECK(CategoricalLogProb(action, out, std, 3) ==
        Approx(std::log(0.25) - 1.0 / 8.0 - std::log(2.0) - 0.5 * std::log(2.0 * M_PI)));
  CHECK(CategoricalEntropy(std::span<const float>(logits, 3)) ==
        Approx(-(0.125 * std::log(0.125) + 0.25 * std::log(0.25) + 0.625 * std::log(0.625))));
  CHECK(CategoricalKl(out, out, std, std, 3) == Approx(0.0).margin(1e-5));
}

TEST_CASE("The categorical PPO loss gradient matches finite differences", "[hrl][categorical]") {
  rl::PpoConfig config;
  config.num_steps_per_env = 4;
  config.num_mini_batches = 1;
  config.actor_hidden_dims = {8};
  config.critic_hidden_dims = {6};
  config.entropy_coef = 0.1;
  config.value_loss_coef = 0.5;
  config.init_noise_std = 0.8;
  config.use_clipped_value_loss = false;
  const int num_envs = 4, obs_size = 3, num_experts = 3, act_size = 4;
  rl::Ppo ppo(config, num_envs, obs_size, act_size, 11, 1);
  rl::RolloutStorage& s = ppo.storage();
  Rng rng = MakeRng(3, "categorical_gradient_test");
  for (float& v : s.observations) v = static_cast<float>(rng.Uniform(-1.5, 1.5));
  const int64_t n = s.num_transitions();
  std::copy(ppo.model().action_std(), ppo.model().action_std() + act_size, s.action_std.begin());
  std::vector<float> out(static_cast<size_t>(n) * act_size);
  ppo.ComputeActionMeans(s.observations.data(), static_cast<int>(n), out.data());
  // Stored actions [one-hot(k), u] and log-probabilities near the current policy (ratios
  // between 0.9 and 1.1, inside the clip range of 0.2, away from the kink).
  for (int64_t k = 0; k < n; ++k) {
    float* a = s.action(k);
    for (int j = 0; j < num_experts; ++j) a[j] = j == k % num_experts ? 1.0f : 0.0f;
    a[num_experts] = static_cast<float>(rng.Uniform(-1, 1));
    std::copy(out.begin() + k * act_size, out.begin() + (k + 1) * act_size, s.action_mean(k));
    s.log_probs[k] = static_cast<float>(
        CategoricalLogProb(std::span<const float>(a, act_size),
                           std::span<const float>(out.data() + k * act_size, act_size),
                           s.action_std, num_experts) +
        rng.Uniform(-0.1, 0.1));
    s.values[k] = static_cast<float>(rng.Uniform(-1, 1));
    s.returns[k] = static_cast<float>(rng.Uniform(-1, 1));
    s.advantages[k] = static_cast<float>(rng.Uniform(-1, 1));
  }
  std::vector<int64_t> rows(n);
  std::iota(rows.begin(), rows.end(), int64_t{0});
  CategoricalPpoUpdate update(ppo, num_experts);
  update.ComputeGradient(ppo, rows.data(), static_cast<int>(n));
  const std::vector<float> analytic(update.gradient(), update.gradient() + ppo.model().flat_size());
  float* params = ppo.model().params();
  int checked = 0;
  for (const rl::ParameterTensor& tensor : ppo.model().tensors()) {
    for (size_t e = 0; e < tensor.size(); ++e) {
      const size_t i = tensor.offset + e;
      // The std entries of the expert outputs are unused: zero gradient.
      const float saved = params[i];
      const float plus = saved + 1e-3f, minus = saved - 1e-3f;
      params[i] = plus;
      const double loss_plus =
          update.ComputeGradient(ppo, rows.data(), static_cast<int>(n)).Total(config);
      params[i] = minus;
      const double loss_minus =
          update.ComputeGradient(ppo, rows.data(), static_cast<int>(n)).Total(config);
      params[i] = saved;
      const double numeric = (loss_plus - loss_minus) / (static_cast<double>(plus) - minus);
      INFO(tensor.name << "[" << e << "]");
      REQUIRE(analytic[i] == Approx(numeric).margin(3e-4).epsilon(1e-2));
      ++checked;
    }
  }
  CHECK(checked == 3 * 8 + 8 + 8 * 4 + 4 + 3 * 6 + 6 + 6 + 1 + 4);
}
