#pragma once
// mtac's joint drive law in MuJoCo (sim/joint_drive.h, as sim/physics_step.cc, step 2): per
// physics step and joint the PD or the actuator network, then the speed limit; written into the
// joint's motor (gear 1).

#include <vector>

#include <mujoco/mujoco.h>

#include "mjsim/mujoco_model.h"
#include "sim/joint_drive.h"
#include "sim/robot_model.h"

namespace mtac::mjsim {

// `target_rad`: the targets q* per joint in body order (RobotData::joint_target_rad's order);
// `actuator_state`: the actuator network's states (RobotData::actuator_state's layout; empty with
// the PD), advanced by one physics step.
inline void SetDriveTorques(const MujocoModel& model, const sim::RobotModel& robot,
                            const double* target_rad, std::vector<double>& actuator_state,
                            mjData* data) {
  for (int dof = 0; dof < robot.num_dofs(); ++dof) {
    const int joint = robot.dof_joint[dof];
    const double q = data->qpos[model.qpos_of_dof(dof)];
    const double qd = data->qvel[model.qvel_of_dof(dof)];
    data->ctrl[model.actuator_of_dof(dof)] = sim::JointDriveTorque(
        robot, target_rad[joint], q, qd, sim::JointNetworkState(actuator_state, joint));
  }
}

}  // namespace mtac::mjsim
