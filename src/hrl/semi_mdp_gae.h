#pragma once
// Generalised advantage estimation over high-level decisions, a semi-Markov process: decision k
// of a robot holds for tau_k control steps, so its discount to the next decision is gamma^tau_k
// (gamma per control step):
//   R_k     = sum_{j < tau_k} gamma^j r_{t_k + j}          (accumulated by the caller)
//   delta_k = R_k + gamma^tau_k (1 - d_k) V_{k+1} - V_k
//   A_k     = delta_k + (gamma^tau_k lambda) (1 - d_k) A_{k+1}
//   G_k     = A_k + V_k
// Transitions are stored decision-major (row k * num_envs + i); V after a robot's last
// transition is last_values[i]. A decision cut by the episode time limit after tau_k steps is
// bootstrapped by the caller with the value of the state where it was cut
// (R_k += gamma^tau_k V(s_cut)) and flagged done.

#include <cstdint>

namespace mtac::hrl {

struct SemiMdpGaeInputs {
  int num_decisions = 0;               // per robot
  int num_envs = 0;                    // robots
  const float* rewards = nullptr;      // (num_decisions x num_envs) R_k
  const int32_t* durations = nullptr;  // (num_decisions x num_envs) tau_k, control steps
  const uint8_t* dones = nullptr;      // (num_decisions x num_envs) 1 when the episode ended
  const float* values = nullptr;       // (num_decisions x num_envs) V(s_k)
  const float* last_values = nullptr;  // (num_envs) V of the state after the last decision
  double gamma = 0.998;                // per control step
  double lam = 0.95;                   // per decision
};

// Writes advantages and returns, each (num_decisions x num_envs).
void ComputeSemiMdpGae(const SemiMdpGaeInputs& in, float* advantages, float* returns);

}  // namespace mtac::hrl
