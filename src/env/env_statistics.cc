#include "env/env_statistics.h"

#include "core/error.h"

namespace mtac::env {

void RobotSums::Pack(double* row) const {
  row[0] = sum_reward;
  row[1] = sum_lin_vel_error_mps;
  row[2] = sum_yaw_rate_error_rad_per_s;
  row[3] = sum_joint_target_error_rad;
  row[4] = sum_terrain_level;
  row[5] = sum_swing_time_s;
  row[6] = episode_reward_total;
  for (int t = 0; t < kNumRewardTerms; ++t) row[7 + t] = episode_reward_terms[t];
}

// num_steps, num_episodes, num_terminations, num_sim_failures, num_first_contacts, then the five
// per-level vectors.
int CountsWidth(int num_levels) { return 5 + 5 * num_levels; }

EnvStatistics CombineStatistics(const std::vector<int64_t>& counts,
                                const std::vector<double>& robot_sums, int num_levels) {
  const size_t width = static_cast<size_t>(CountsWidth(num_levels));
  ThrowUnless(counts.size() % width == 0 && robot_sums.size() % RobotSums::kWidth == 0,
              "environment statistics: parts of the wrong size");
  EnvStatistics s;
  for (auto* v : {&s.level_counts, &s.level_episodes, &s.level_falls, &s.level_promotions,
                  &s.level_demotions})
    v->assign(static_cast<size_t>(num_levels), 0);
  for (size_t at = 0; at < counts.size(); at += width) {
    const int64_t* c = counts.data() + at;
    s.num_steps += c[0];
    s.num_episodes += c[1];
    s.num_terminations += c[2];
    s.num_sim_failures += c[3];
    s.num_first_contacts += c[4];
    int k = 5;
    for (auto* v : {&s.level_counts, &s.level_episodes, &s.level_falls, &s.level_promotions,
                    &s.level_demotions})
      for (long& x : *v) x += c[k++];
  }
  for (size_t at = 0; at < robot_sums.size(); at += RobotSums::kWidth) {
    const double* row = robot_sums.data() + at;
    s.sum_reward += row[0];
    s.sum_lin_vel_error_mps += row[1];
    s.sum_yaw_rate_error_rad_per_s += row[2];
    s.sum_joint_target_error_rad += row[3];
    s.sum_terrain_level += row[4];
    s.sum_swing_time_s += row[5];
    s.episode_reward_total += row[6];
    for (int t = 0; t < kNumRewardTerms; ++t) s.episode_reward_terms[t] += row[7 + t];
  }
  return s;
}

}  // namespace mtac::env
