#include "policy/single_policy_driver.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace mtac::policy {

SinglePolicyDriver::SinglePolicyDriver(LoadedPolicy policy, int num_robots)
    : policy_(std::move(policy)), num_robots_(num_robots), inference_(*policy_.model, num_robots) {}

void SinglePolicyDriver::Act(const env::LocomotionEnv& env, std::span<const float> observations,
                             std::span<float> actions) {
  if (env.num_envs() != num_robots_)
    throw Error(policy_.path.string() + ": the driver was built for " +
                std::to_string(num_robots_) + " robots, the environment has " +
                std::to_string(env.num_envs()));
  if (env.observation_size() != policy_.observation_size ||
      env.action_size() != policy_.action_size)
    throw Error(policy_.path.string() + ": the policy's observation and action sizes (" +
                std::to_string(policy_.observation_size) + ", " +
                std::to_string(policy_.action_size) + ") differ from its environment's (" +
                std::to_string(env.observation_size()) + ", " + std::to_string(env.action_size()) +
                ")");
  if (env.batch().num_active() == num_robots_) {
    inference_.Act(observations.data(), num_robots_, actions.data());
    return;
  }
  // Only the active robots (inference is row by row, so their actions are the same).
  const size_t obs_size = static_cast<size_t>(policy_.observation_size);
  const size_t act_size = static_cast<size_t>(policy_.action_size);
  gathered_observations_.resize(static_cast<size_t>(num_robots_) * obs_size);
  gathered_actions_.resize(static_cast<size_t>(num_robots_) * act_size);
  int rows = 0;
  for (int i = 0; i < num_robots_; ++i)
    if (env.active(i))
      std::copy_n(observations.data() + i * obs_size, obs_size,
                  gathered_observations_.data() + rows++ * obs_size);
  if (rows > 0) inference_.Act(gathered_observations_.data(), rows, gathered_actions_.data());
  rows = 0;
  for (int i = 0; i < num_robots_; ++i)
    if (env.active(i))
      std::copy_n(gathered_actions_.data() + rows++ * act_size, act_size,
                  actions.data() + i * act_size);
}

}  // namespace mtac::policy
