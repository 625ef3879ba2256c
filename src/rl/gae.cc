#include "rl/gae.h"

#include <cmath>

namespace mtac::rl {

void ComputeGae(const GaeInputs& in, float* advantages, float* returns) {
  const int n = in.num_envs;
  for (int i = 0; i < n; ++i) {
    double next_advantage = 0.0;
    double next_value = in.last_values[i];
    for (int t = in.num_steps - 1; t >= 0; --t) {
      const int64_t k = static_cast<int64_t>(t) * n + i;
      const double not_done = in.dones[k] ? 0.0 : 1.0;
      const double value = in.values[k];
      const double delta = in.rewards[k] + in.gamma * not_done * next_value - value;
      const double advantage = delta + in.gamma * in.lam * not_done * next_advantage;
      advantages[k] = static_cast<float>(advantage);
      returns[k] = static_cast<float>(advantage + value);
      next_advantage = advantage;
      next_value = value;
    }
  }
}

void AddTimeOutBootstrap(int num_envs, const uint8_t* time_outs, const float* values, double gamma,
                         float* rewards) {
  for (int i = 0; i < num_envs; ++i)
    if (time_outs[i]) rewards[i] = static_cast<float>(rewards[i] + gamma * values[i]);
}

void NormalizeAdvantages(float* advantages, int64_t size) {
  double sum = 0.0;
  for (int64_t k = 0; k < size; ++k) sum += advantages[k];
  const double mean = sum / static_cast<double>(size);
  double sum_sq = 0.0;
  for (int64_t k = 0; k < size; ++k) sum_sq += (advantages[k] - mean) * (advantages[k] - mean);
  const double std = size > 1 ? std::sqrt(sum_sq / static_cast<double>(size - 1)) : 0.0;
  const double scale = 1.0 / (std + 1e-8);
  for (int64_t k = 0; k < size; ++k)
    advantages[k] = static_cast<float>((advantages[k] - mean) * scale);
}

}  // namespace mtac::rl
