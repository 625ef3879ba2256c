#pragma once
// Generalised advantage estimation over a rollout of num_steps x num_envs transitions, stored
// step-major (index t * num_envs + i), as rsl_rl's RolloutStorage.compute_returns:
//   delta_t = r_t + gamma (1 - d_t) V_{t+1} - V_t
//   A_t     = delta_t + gamma lambda (1 - d_t) A_{t+1}
//   R_t     = A_t + V_t
// where V_T is the value of the observation after the last step. Time-out bootstrapping
// (r_t += gamma V(s_t) when the episode hit its time limit) is applied to the rewards before,
// when the transition is recorded (see AddTimeOutBootstrap).

#include <cstdint>

namespace mtac::rl {

struct GaeInputs {
  int num_steps = 0;
  int num_envs = 0;
  const float* rewards = nullptr;      // (num_steps x num_envs), bootstrapped on time-outs
  const uint8_t* dones = nullptr;      // (num_steps x num_envs), 1 when the episode ended
  const float* values = nullptr;       // (num_steps x num_envs), V(s_t)
  const float* last_values = nullptr;  // (num_envs), V(s_T)
  double gamma = 0.99;
  double lam = 0.95;
};

// Writes advantages and returns, each (num_steps x num_envs).
void ComputeGae(const GaeInputs& in, float* advantages, float* returns);

// rewards[i] += gamma * values[i] where time_outs[i] is 1, for i < num_envs.
void AddTimeOutBootstrap(int num_envs, const uint8_t* time_outs, const float* values, double gamma,
                         float* rewards);

// advantages <- (advantages - mean) / (std + 1e-8), std with Bessel's correction (torch.std).
void NormalizeAdvantages(float* advantages, int64_t size);

}  // namespace mtac::rl
