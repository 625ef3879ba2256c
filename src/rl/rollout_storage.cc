#include "rl/rollout_storage.h"

namespace mtac::rl {

RolloutStorage::RolloutStorage(int num_steps, int num_envs, int observation_size, int action_size)
    : num_steps_(num_steps),
      num_envs_(num_envs),
      observation_size_(observation_size),
      action_size_(action_size) {
  const size_t n = static_cast<size_t>(num_steps) * num_envs;
  observations_.assign(n * observation_size, 0.0f);
  actions_.assign(n * action_size, 0.0f);
  action_means_.assign(n * action_size, 0.0f);
  rewards_.assign(n, 0.0f);
  dones_.assign(n, 0);
  values_.assign(n, 0.0f);
  log_probs_.assign(n, 0.0f);
  returns_.assign(n, 0.0f);
  advantages_.assign(n, 0.0f);
  action_std_.assign(action_size, 0.0f);
  last_observations_.assign(static_cast<size_t>(num_envs) * observation_size, 0.0f);
  last_values_.assign(num_envs, 0.0f);
}

}  // namespace mtac::rl
