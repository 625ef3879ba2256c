#pragma once
// The joint drive law shared by the engines (Simbody's physics_step.cc, MuJoCo's drive_torque.h)
// and the environment's torque readings: per physics step, the PD or the actuator network for
// every joint (sim.actuator.model, docs/simulation.md "Actuator"), then no torque that pushes a
// joint further past the speed limit. Plain C++17.

#include <algorithm>
#include <vector>

#include "sim/robot_model.h"

namespace mtac::sim {

// The torques in N m of all joints (body order) from their targets' errors q* - q and their
// rates. With the actuator network this advances `actuator_state` (RobotData::actuator_state's
// layout) by one physics step; with the PD it is not read.
inline void DriveTorques(const RobotModel& model, const double* position_error_rad,
                         const double* joint_vel_rad_per_s, std::vector<double>& actuator_state,
                         double* torque_Nm) {
  const SimConfig& cfg = model.config;
  const int n = model.num_joints;
  if (model.actuator_network) {
    model.actuator_network->Step(n, position_error_rad, joint_vel_rad_per_s, actuator_state.data(),
                                 torque_Nm);
  } else {
    for (int j = 0; j < n; ++j)
      torque_Nm[j] = std::clamp(
          cfg.kp_Nm_per_rad * position_error_rad[j] - cfg.kd_Nms_per_rad * joint_vel_rad_per_s[j],
          -cfg.torque_limit_Nm, cfg.torque_limit_Nm);
  }
  const double vmax = cfg.joint_speed_limit_rad_per_s;
  for (int j = 0; j < n; ++j) {
    const double qd = joint_vel_rad_per_s[j];
    if ((qd > vmax && torque_Nm[j] > 0.0) || (qd < -vmax && torque_Nm[j] < 0.0))
      torque_Nm[j] = 0.0;  // speed limit
  }
}

}  // namespace mtac::sim
