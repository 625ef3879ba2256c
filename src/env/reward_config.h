#pragma once
// Reward scales and parameters (docs/previous_work.md, section 3). Every scale is multiplied by
// the policy dt once; a scale of 0 switches its term off. Defaults are legged_gym's ANYmal C
// rough values.

#include "core/config.h"

namespace mtac::env {

struct RewardScales {
  double tracking_lin_vel = 1.0;
  double tracking_ang_vel = 0.5;
  double lin_vel_z = -2.0;
  double ang_vel_xy = -0.05;
  double orientation = 0.0;
  double torques = -1e-5;
  double dof_vel = 0.0;
  double dof_acc = -2.5e-7;
  double base_height = 0.0;
  double feet_air_time = 1.0;
  double collision = -1.0;
  double feet_stumble = 0.0;
  double action_rate = -0.01;
  double stand_still = 0.0;
  double termination = 0.0;
  double feet_contact_forces = 0.0;
  template <class V>
  void Visit(V& v) {
    v("tracking_lin_vel", tracking_lin_vel);
    v("tracking_ang_vel", tracking_ang_vel);
    v("lin_vel_z", lin_vel_z);
    v("ang_vel_xy", ang_vel_xy);
    v("orientation", orientation);
    v("torques", torques);
    v("dof_vel", dof_vel);
    v("dof_acc", dof_acc);
    v("base_height", base_height);
    v("feet_air_time", feet_air_time);
    v("collision", collision);
    v("feet_stumble", feet_stumble);
    v("action_rate", action_rate);
    v("stand_still", stand_still);
    v("termination", termination);
    v("feet_contact_forces", feet_contact_forces);
  }
};

struct RewardConfig {
  RewardScales scales;
  double tracking_sigma = 0.25;
  bool only_positive_rewards = true;  // the paper's "always positive" reward
  double base_height_target_m = 0.5;
  double max_contact_force_N = 500.0;
  double feet_air_time_target_s = 0.5;
  template <class V>
  void Visit(V& v) {
    v("scales", scales);
    v("tracking_sigma", tracking_sigma, config::Check::Positive());
    v("only_positive_rewards", only_positive_rewards);
    v("base_height_target_m", base_height_target_m);
    v("max_contact_force_N", max_contact_force_N, config::Check::NonNegative());
    v("feet_air_time_target_s", feet_air_time_target_s, config::Check::NonNegative());
  }
};

}  // namespace mtac::env
