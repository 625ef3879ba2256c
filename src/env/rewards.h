#pragma once
// The reward terms of docs/previous_work.md, section 3.1 at one policy step of one robot. Each
// term is computed unscaled; the reward is sum_i scale_i * dt * term_i, clipped at zero when
// only_positive_rewards is on, with the termination term added after the clip (as legged_gym).

#include <array>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "env/commands.h"
#include "env/reward_config.h"

namespace mtac::env {

enum RewardTerm {
  kTrackingLinVel,
  kTrackingAngVel,
  kLinVelZ,
  kAngVelXy,
  kOrientation,
  kTorques,
  kDofVel,
  kDofAcc,
  kBaseHeight,
  kFeetAirTime,
  kCollision,
  kFeetStumble,
  kActionRate,
  kStandStill,
  kTermination,
  kFeetContactForces,
  kNumRewardTerms
};

// Names as in the config (rewards.scales.NAME) and the training log.
std::string_view RewardTermName(int term);
// The scale of each term, in RewardTerm order.
std::array<double, kNumRewardTerms> ScalesOf(const RewardScales& scales);

// What the terms read at one policy step (all in SI; B = base frame).
struct RewardInputs {
  Eigen::Vector3d v_GB_B = Eigen::Vector3d::Zero();  // base linear velocity, m/s
  Eigen::Vector3d w_GB_B = Eigen::Vector3d::Zero();  // base angular velocity, rad/s
  Eigen::Vector3d g_B = Eigen::Vector3d(0, 0, -1);   // projected gravity unit vector
  Command command;                                   // with the yaw rate already resolved
  double base_height_above_ground_m = 0.0;           // mean over height samples under the base
  std::span<const double> torques_Nm;                // of the last physics substep
  std::span<const double> joint_vel_rad_per_s;
  std::span<const double> last_joint_vel_rad_per_s;
  std::span<const double> joint_pos_minus_default_rad;
  std::span<const float> action;
  std::span<const float> last_action;
  double feet_air_time_term = 0.0;           // FeetAirTime::Update's sum
  int num_collisions = 0;                    // penalised bodies with contact force > 0.1 N
  bool any_foot_stumbles = false;            // a foot with |F_xy| > 5 |F_z|
  double feet_contact_force_excess_N = 0.0;  // sum over feet of max(|F| - max_contact_force, 0)
  bool terminated = false;                   // reset for a reason other than the time-out
};

// Fills `terms` with the unscaled value of every term.
void ComputeRewardTerms(const RewardConfig& config, const RewardInputs& in, double dt_s,
                        std::array<double, kNumRewardTerms>& terms);

// The step reward from unscaled terms; `weighted` receives scale * dt * term per term.
double CombineRewards(const RewardConfig& config, const std::array<double, kNumRewardTerms>& terms,
                      double dt_s, std::array<double, kNumRewardTerms>& weighted);

}  // namespace mtac::env
