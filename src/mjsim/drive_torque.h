#pragma once
// mtac's joint drive law in MuJoCo (sim/joint_drive.h, as sim/physics_step.cc, step 2): per
// physics step and joint the PD or the actuator network, then the speed limit; written into the
// joint's motor (gear 1).

#include <array>
#include <vector>

#include <mujoco/mujoco.h>

#include "mjsim/mujoco_model.h"
#include "sim/joint_drive.h"
#include "sim/robot_data.h"
#include "sim/robot_model.h"

namespace mtac::mjsim {

// `target_rad`: the targets q* per joint in body order (RobotData::joint_target_rad's order);
// `actuator_state`: the actuator network's states (RobotData::actuator_state's layout; empty with
// the PD), advanced by one physics step.
inline void SetDriveTorques(const MujocoModel& model, const sim::RobotModel& robot,
                            const double* target_rad, std::vector<double>& actuator_state,
                            mjData* data) {
  std::array<double, sim::kMaxCoordinates> error, rate, tau;  // per joint, body order
  for (int dof = 0; dof < robot.num_dofs(); ++dof) {
    const int joint = robot.dof_joint[dof];
    error[joint] = target_rad[joint] - data->qpos[model.qpos_of_dof(dof)];
    rate[joint] = data->qvel[model.qvel_of_dof(dof)];
  }
  sim::DriveTorques(robot, error.data(), rate.data(), actuator_state, tau.data());
  for (int dof = 0; dof < robot.num_dofs(); ++dof)
    data->ctrl[model.actuator_of_dof(dof)] = tau[robot.dof_joint[dof]];
}

}  // namespace mtac::mjsim
