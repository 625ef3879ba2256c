#pragma once
// mtac's PD law in MuJoCo (as sim/physics_step.cc, step 2): per physics step and joint
// tau = clip(Kp (q* - q) - Kd qd, +-torque_limit), and no torque that pushes a joint further past
// the speed limit; written into the joint's motor (gear 1).

#include <mujoco/mujoco.h>

#include "mjsim/mujoco_model.h"
#include "sim/robot_model.h"

namespace mtac::mjsim {

// `target_rad`: the PD targets q* per joint in body order (RobotData::joint_target_rad's order).
inline void SetPdTorques(const MujocoModel& model, const sim::RobotModel& robot,
                         const double* target_rad, mjData* data) {
  const sim::SimConfig& cfg = robot.config;
  for (int dof = 0; dof < robot.num_dofs(); ++dof) {
    const double q = data->qpos[model.qpos_of_dof(dof)];
    const double qd = data->qvel[model.qvel_of_dof(dof)];
    const double target = target_rad[robot.dof_joint[dof]];
    double tau = cfg.kp_Nm_per_rad * (target - q) - cfg.kd_Nms_per_rad * qd;
    tau = tau < -cfg.torque_limit_Nm ? -cfg.torque_limit_Nm
                                     : (tau > cfg.torque_limit_Nm ? cfg.torque_limit_Nm : tau);
    const double vmax = cfg.joint_speed_limit_rad_per_s;
    if ((qd > vmax && tau > 0.0) || (qd < -vmax && tau < 0.0)) tau = 0.0;
    data->ctrl[model.actuator_of_dof(dof)] = tau;
  }
}

}  // namespace mtac::mjsim
