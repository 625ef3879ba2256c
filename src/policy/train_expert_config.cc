#include "policy/train_expert_config.h"

namespace mtac::policy {

env::RewardConfig TrainExpertConfig::RewardsAt(long iteration) const {
  env::RewardConfig rewards = env.rewards;
  rewards.scales = env::ScheduledRewardScales(env.rewards.scales, reward_schedule, iteration);
  rewards.only_positive_rewards =
      env.rewards.only_positive_rewards && (only_positive_rewards_until_iteration == 0 ||
                                            iteration <= only_positive_rewards_until_iteration);
  return rewards;
}

std::string TrainExpertConfig::Validate() const {
  if (const std::string sim_problem = sim.Validate(); !sim_problem.empty()) return sim_problem;
  if (const std::string budget = ppo.CheckBudget(env.num_envs, "env.num_envs"); !budget.empty())
    return budget;
  const long transitions = static_cast<long>(env.num_envs) * ppo.num_steps_per_env;
  if (transitions < ppo.num_mini_batches)
    return "ppo.num_mini_batches: expected at most env.num_envs * ppo.num_steps_per_env = " +
           std::to_string(transitions) + ", got " + std::to_string(ppo.num_mini_batches);
  if (static_cast<int>(sim.default_joint_pos_rad.size()) !=
      static_cast<int>(sim.joint_names.size()))
    return "sim.default_joint_pos_rad: expected one value per entry of sim.joint_names";
  if (only_positive_rewards_until_iteration > 0 && !env.rewards.only_positive_rewards)
    return "only_positive_rewards_until_iteration: expected 0 when env.rewards."
           "only_positive_rewards is false (there is no clip to end), got " +
           std::to_string(only_positive_rewards_until_iteration);
  return env::ValidateRewardSchedule(reward_schedule, "reward_schedule");
}

}  // namespace mtac::policy
