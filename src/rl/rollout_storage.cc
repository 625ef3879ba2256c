#include "rl/rollout_storage.h"

namespace mtac::rl {

RolloutStorage::RolloutStorage(int num_steps, int num_envs, int observation_size, int action_size)
    : num_steps_(num_steps),
      num_envs_(num_envs),
      observation_size_(observation_size),
      action_size_(action_size) {
  const size_t n = static_cast<size_t>(num_steps) * num_envs;
  observations.assign(n * observation_size, 0.0f);
  actions.assign(n * action_size, 0.0f);
  action_means.assign(n * action_size, 0.0f);
  rewards.assign(n, 0.0f);
  dones.assign(n, 0);
  time_outs.assign(n, 0);
  values.assign(n, 0.0f);
  log_probs.assign(n, 0.0f);
  returns.assign(n, 0.0f);
  advantages.assign(n, 0.0f);
  action_std.assign(action_size, 0.0f);
  last_observations.assign(static_cast<size_t>(num_envs) * observation_size, 0.0f);
  last_values.assign(num_envs, 0.0f);
}

}  // namespace mtac::rl
