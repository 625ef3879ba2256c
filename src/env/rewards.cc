#include "env/rewards.h"

#include <algorithm>
#include <cmath>

namespace mtac::env {

std::string_view RewardTermName(int term) {
  static constexpr std::array<std::string_view, kNumRewardTerms> kNames = {
      "tracking_lin_vel", "tracking_ang_vel", "lin_vel_z",   "ang_vel_xy",
      "orientation",      "torques",          "dof_vel",     "dof_acc",
      "base_height",      "feet_air_time",    "collision",   "feet_stumble",
      "action_rate",      "stand_still",      "termination", "feet_contact_forces"};
  return kNames[term];
}

std::array<double, kNumRewardTerms> ScalesOf(const RewardScales& s) {
  return {s.tracking_lin_vel, s.tracking_ang_vel, s.lin_vel_z,   s.ang_vel_xy,
          s.orientation,      s.torques,          s.dof_vel,     s.dof_acc,
          s.base_height,      s.feet_air_time,    s.collision,   s.feet_stumble,
          s.action_rate,      s.stand_still,      s.termination, s.feet_contact_forces};
}

namespace {

template <class A, class B>
double SumSquaredDiff(std::span<A> a, std::span<B> b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    s += d * d;
  }
  return s;
}

double SumSquares(std::span<const double> a) {
  double s = 0.0;
  for (double x : a) s += x * x;
  return s;
}

}  // namespace

void ComputeRewardTerms(const RewardConfig& config, const RewardInputs& in, double dt_s,
                        std::array<double, kNumRewardTerms>& t) {
  const Command& c = in.command;
  const double command_xy = std::hypot(c.lin_vel_x_mps, c.lin_vel_y_mps);
  const double ex = c.lin_vel_x_mps - in.v_GB_B.x();
  const double ey = c.lin_vel_y_mps - in.v_GB_B.y();
  const double ez = c.ang_vel_yaw_rad_per_s - in.w_GB_B.z();
  t[kTrackingLinVel] = std::exp(-(ex * ex + ey * ey) / config.tracking_sigma);
  t[kTrackingAngVel] = std::exp(-(ez * ez) / config.tracking_sigma);
  t[kLinVelZ] = in.v_GB_B.z() * in.v_GB_B.z();
  t[kAngVelXy] = in.w_GB_B.x() * in.w_GB_B.x() + in.w_GB_B.y() * in.w_GB_B.y();
  t[kOrientation] = in.g_B.x() * in.g_B.x() + in.g_B.y() * in.g_B.y();
  t[kTorques] = SumSquares(in.torques_Nm);
  t[kDofVel] = SumSquares(in.joint_vel_rad_per_s);
  t[kDofAcc] = SumSquaredDiff(in.last_joint_vel_rad_per_s, in.joint_vel_rad_per_s) / (dt_s * dt_s);
  const double dh = in.base_height_above_ground_m - config.base_height_target_m;
  t[kBaseHeight] = dh * dh;
  t[kFeetAirTime] = command_xy > 0.1 ? in.feet_air_time_term : 0.0;
  t[kCollision] = in.num_collisions;
  t[kFeetStumble] = in.any_foot_stumbles ? 1.0 : 0.0;
  t[kActionRate] = SumSquaredDiff(in.last_action, in.action);
  double stand = 0.0;
  for (double q : in.joint_pos_minus_default_rad) stand += std::abs(q);
  t[kStandStill] = command_xy < 0.1 ? stand : 0.0;
  t[kTermination] = in.terminated ? 1.0 : 0.0;
  t[kFeetContactForces] = in.feet_contact_force_excess_N;
}

double CombineRewards(const RewardConfig& config, const std::array<double, kNumRewardTerms>& terms,
                      double dt_s, std::array<double, kNumRewardTerms>& weighted) {
  const auto scales = ScalesOf(config.scales);
  double reward = 0.0;
  for (int i = 0; i < kNumRewardTerms; ++i) {
    weighted[i] = scales[i] * dt_s * terms[i];
    if (i != kTermination) reward += weighted[i];
  }
  if (config.only_positive_rewards) reward = std::max(reward, 0.0);
  return reward + weighted[kTermination];
}

}  // namespace mtac::env
