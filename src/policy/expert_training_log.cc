#include "policy/expert_training_log.h"

#include <algorithm>

#include "env/rewards.h"

namespace mtac::policy {

std::vector<std::string> ExpertLogColumns(int num_levels) {
  std::vector<std::string> columns = {"iteration",
                                      "mean_step_reward",
                                      "mean_episode_return",
                                      "mean_episode_length",
                                      "terrain_level",
                                      "lin_vel_error_mps",
                                      "yaw_rate_error_rad_per_s",
                                      "joint_target_error_rad",
                                      "fall_rate",
                                      "mean_swing_time_s",
                                      "touchdowns_per_robot_s",
                                      "surrogate_loss",
                                      "value_loss",
                                      "entropy",
                                      "kl",
                                      "learning_rate",
                                      "action_std",
                                      "collection_time_s",
                                      "learning_time_s",
                                      "steps_per_s",
                                      "wall_time_s",
                                      "sim_failures"};
  for (int t = 0; t < env::kNumRewardTerms; ++t)
    columns.push_back("reward_" + std::string(env::RewardTermName(t)));
  for (int l = 0; l < num_levels; ++l) columns.push_back("level_fraction_" + std::to_string(l));
  // Curriculum episodes ended per level in this iteration, and of those falls, promotions and
  // demotions (counts; the training report sums them over the last iterations).
  for (const char* what :
       {"level_episodes_", "level_falls_", "level_promotions_", "level_demotions_"})
    for (int l = 0; l < num_levels; ++l) columns.push_back(what + std::to_string(l));
  return columns;
}

std::vector<double> ExpertLogRow(const rl::IterationStats& it, const env::EnvStatistics& s,
                                 double dt_s, double wall_time_s) {
  const double steps = std::max<long>(s.num_steps, 1);
  const double episodes = std::max<long>(s.num_episodes, 1);
  std::vector<double> row = {static_cast<double>(it.iteration),
                             s.sum_reward / steps,
                             it.mean_episode_return,
                             it.mean_episode_length,
                             s.sum_terrain_level / steps,
                             s.sum_lin_vel_error_mps / steps,
                             s.sum_yaw_rate_error_rad_per_s / steps,
                             s.sum_joint_target_error_rad / steps,
                             s.num_episodes ? s.num_terminations / episodes : 0.0,
                             s.num_first_contacts ? s.sum_swing_time_s / s.num_first_contacts : 0.0,
                             s.num_first_contacts / (steps * dt_s),
                             it.update.mean_surrogate_loss,
                             it.update.mean_value_loss,
                             it.update.mean_entropy,
                             it.update.mean_kl,
                             it.update.learning_rate,
                             it.mean_action_std,
                             it.collection_time_s,
                             it.learning_time_s,
                             it.steps_per_s,
                             wall_time_s,
                             static_cast<double>(s.num_sim_failures)};
  for (int t = 0; t < env::kNumRewardTerms; ++t)
    row.push_back(s.num_episodes ? s.episode_reward_terms[t] / episodes : 0.0);
  for (long count : s.level_counts) row.push_back(count / steps);
  for (const auto* counts :
       {&s.level_episodes, &s.level_falls, &s.level_promotions, &s.level_demotions})
    for (long count : *counts) row.push_back(static_cast<double>(count));
  return row;
}

}  // namespace mtac::policy
