#pragma once
// The transitions of one rollout, num_steps x num_envs, stored step-major (row t * num_envs + i)
// as rsl_rl's RolloutStorage, allocated once. The arrays are public data: the collector
// (rl::OnPolicyRunner, hrl::HighLevelTrainer) fills them, GAE and the PPO update read them.

#include <cstdint>
#include <vector>

#include "rl/matrix.h"

namespace mtac::rl {

class RolloutStorage {
 public:
  RolloutStorage(int num_steps, int num_envs, int observation_size, int action_size);

  int num_steps() const { return num_steps_; }
  int num_envs() const { return num_envs_; }
  int64_t num_transitions() const { return static_cast<int64_t>(num_steps_) * num_envs_; }
  int observation_size() const { return observation_size_; }
  int action_size() const { return action_size_; }

  // Row `row` of a per-transition array; the rows of step t start at t * num_envs.
  float* observation(int64_t row) { return observations.data() + row * observation_size_; }
  const float* observation(int64_t row) const {
    return observations.data() + row * observation_size_;
  }
  float* action(int64_t row) { return actions.data() + row * action_size_; }
  const float* action(int64_t row) const { return actions.data() + row * action_size_; }
  float* action_mean(int64_t row) { return action_means.data() + row * action_size_; }
  const float* action_mean(int64_t row) const { return action_means.data() + row * action_size_; }

  // (num_steps * num_envs x observation_size): s_t.
  AlignedFloats observations;
  // (num_steps * num_envs x action_size): a_t sampled, and the policy mean at collection.
  AlignedFloats actions;
  AlignedFloats action_means;
  // (num_steps * num_envs): r_t (time-out bootstrapped), done flags, time-out flags (done by the
  // time limit alone), V(s_t), log pi(a_t | s_t).
  std::vector<float> rewards;
  std::vector<uint8_t> dones;
  std::vector<uint8_t> time_outs;
  std::vector<float> values;
  std::vector<float> log_probs;
  // (num_steps * num_envs): GAE returns R_t and advantages A_t (normalised after ComputeReturns).
  std::vector<float> returns;
  std::vector<float> advantages;
  // (action_size): the state-independent std during collection.
  std::vector<float> action_std;
  // (num_envs x observation_size) and (num_envs): s_T after the last step and V(s_T).
  AlignedFloats last_observations;
  std::vector<float> last_values;

 private:
  int num_steps_ = 0;
  int num_envs_ = 0;
  int observation_size_ = 0;
  int action_size_ = 0;
};

}  // namespace mtac::rl
