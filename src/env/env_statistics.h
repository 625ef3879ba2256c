#pragma once
// The training statistics of a locomotion environment (LocomotionEnv::TakeStatistics): counts,
// and sums of non-integer quantities that are kept per robot and added in robot order, so that the
// totals are the same bits however the robots are split between processes (data-parallel
// training, docs/cluster.md).

#include <array>
#include <cstdint>
#include <vector>

#include "env/rewards.h"

namespace mtac::env {

// Sums over the steps and episodes since the last TakeStatistics().
struct EnvStatistics {
  long num_steps = 0;                  // robot steps
  long num_episodes = 0;               // episodes ended (terminated or timed out)
  long num_terminations = 0;           // episodes ended by a termination (falls)
  double sum_reward = 0.0;             // step rewards
  long num_sim_failures = 0;           // robots whose simulated state became non-finite (reset)
  double sum_lin_vel_error_mps = 0.0;  // |cmd_xy - v_xy| per robot step
  double sum_yaw_rate_error_rad_per_s = 0.0;
  double sum_joint_target_error_rad = 0.0;  // mean over joints of |q* - q| per robot step
  double sum_terrain_level = 0.0;           // per robot step
  std::vector<long> level_counts;           // robot steps spent at each terrain level
  // Curriculum episodes ended at each terrain level (the level the episode was played on), and of
  // those: ended by a fall (termination or simulator failure), promoted, demoted.
  std::vector<long> level_episodes, level_falls, level_promotions, level_demotions;
  long num_first_contacts = 0;    // foot touch-downs
  double sum_swing_time_s = 0.0;  // air time of those swings
  // Per-term reward sums of ended episodes, each divided by episode_length_s (as legged_gym logs).
  std::array<double, kNumRewardTerms> episode_reward_terms{};
  double episode_reward_total = 0.0;
};

// One robot's share of EnvStatistics' non-integer sums, in the same units.
struct RobotSums {
  double sum_reward = 0.0;
  double sum_lin_vel_error_mps = 0.0;
  double sum_yaw_rate_error_rad_per_s = 0.0;
  double sum_joint_target_error_rad = 0.0;
  double sum_terrain_level = 0.0;
  double sum_swing_time_s = 0.0;
  std::array<double, kNumRewardTerms> episode_reward_terms{};
  double episode_reward_total = 0.0;
  static constexpr int kWidth = 7 + kNumRewardTerms;  // doubles in Pack's row
  void Pack(double* row) const;
};

// The statistics of a block of robots as plain numbers: the counts (EnvStatistics' integers and
// per-level vectors, CountsWidth(num_levels) of them) and RobotSums rows, one per robot in order.
struct StatisticsParts {
  std::vector<int64_t> counts;
  std::vector<double> robot_sums;
};
int CountsWidth(int num_levels);

// `counts` holds the count vectors of one or more blocks one after the other (added up, exactly)
// and `robot_sums` their robots' rows in robot order (added in that order).
EnvStatistics CombineStatistics(const std::vector<int64_t>& counts,
                                const std::vector<double>& robot_sums, int num_levels);

}  // namespace mtac::env
