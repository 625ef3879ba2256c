#include "hrl/mtac_policy_driver.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace mtac::hrl {

MtacPolicyDriver::MtacPolicyDriver(LoadedHighPolicy policy, int num_robots)
    : policy_(std::move(policy)),
      controller_(policy_.experts, policy_.config.controller, num_robots,
                  policy_.experts->low_level_config().sim.dt_s *
                      policy_.experts->low_level_config().sim.decimation),
      inference_(*policy_.model, num_robots),
      batch_observations_(static_cast<size_t>(num_robots) * controller_.high_observation_size()),
      batch_actions_(static_cast<size_t>(num_robots) * controller_.high_action_size()) {
  if (controller_.high_observation_size() != policy_.observation_size ||
      controller_.high_action_size() != policy_.action_size)
    throw Error(policy_.path.string() +
                ": the high-level network's sizes do not match its controller config");
}

void MtacPolicyDriver::Act(const env::LocomotionEnv& env, std::span<const float> observations,
                           std::span<float> actions) {
  if (env.num_envs() != controller_.num_robots())
    throw Error(policy_.path.string() + ": the controller was built for " +
                std::to_string(controller_.num_robots()) + " robots, the environment has " +
                std::to_string(env.num_envs()));
  // The experts were checked to share their sizes when loaded, so the first stands for all.
  const policy::LoadedPolicy& expert = policy_.experts->policies.front();
  if (env.observation_size() != expert.observation_size || env.action_size() != expert.action_size)
    throw Error(policy_.path.string() + ": its experts' observation and action sizes (" +
                std::to_string(expert.observation_size) + ", " +
                std::to_string(expert.action_size) + ") differ from the environment's (" +
                std::to_string(env.observation_size()) + ", " + std::to_string(env.action_size()) +
                ")");
  const std::vector<int>& due = controller_.FindDueRobots(env, observations);
  const int obs_size = controller_.high_observation_size();
  const int act_size = controller_.high_action_size();
  for (size_t r = 0; r < due.size(); ++r) {
    const auto row = controller_.high_observation(due[r]);
    std::copy(row.begin(), row.end(), batch_observations_.begin() + r * obs_size);
  }
  if (!due.empty())
    inference_.Act(batch_observations_.data(), static_cast<int>(due.size()), batch_actions_.data());
  for (size_t r = 0; r < due.size(); ++r)
    controller_.Decide(due[r],
                       std::span<const float>(batch_actions_).subspan(r * act_size, act_size));
  controller_.ComputeActions(env, observations, actions);
}

}  // namespace mtac::hrl
