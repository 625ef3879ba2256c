#include "hrl/semi_mdp_gae.h"

#include <cmath>

namespace mtac::hrl {

void ComputeSemiMdpGae(const SemiMdpGaeInputs& in, float* advantages, float* returns) {
  for (int i = 0; i < in.num_envs; ++i) {
    double next_value = in.last_values[i];
    double next_advantage = 0.0;
    for (int k = in.num_decisions - 1; k >= 0; --k) {
      const int64_t row = static_cast<int64_t>(k) * in.num_envs + i;
      const double discount = std::pow(in.gamma, in.durations[row]);
      const double not_done = in.dones[row] ? 0.0 : 1.0;
      const double delta = in.rewards[row] + discount * not_done * next_value - in.values[row];
      const double advantage = delta + discount * in.lam * not_done * next_advantage;
      advantages[row] = static_cast<float>(advantage);
      returns[row] = static_cast<float>(advantage + in.values[row]);
      next_value = in.values[row];
      next_advantage = advantage;
    }
  }
}

}  // namespace mtac::hrl
