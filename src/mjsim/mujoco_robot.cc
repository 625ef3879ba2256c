#include "mjsim/mujoco_robot.h"

#include <algorithm>
#include <utility>

#include "mjsim/drive_torque.h"

namespace mtac::mjsim {

MujocoRobot::MujocoRobot(std::shared_ptr<const MujocoModel> model,
                         std::shared_ptr<const sim::RobotModel> robot)
    : model_(std::move(model)), robot_(std::move(robot)), data_(mj_makeData(model_->get())) {
  target_rad_.assign(robot_->num_dofs(), 0.0);
  if (robot_->actuator_network)
    actuator_state_.assign(robot_->num_joints * sim::ActuatorNetwork::kStateSize, 0.0);
  Reset(sim::Vec3(0, 0, 0.6), Eigen::Quaterniond::Identity());
}

MujocoRobot::~MujocoRobot() { mj_deleteData(data_); }

void MujocoRobot::Reset(const sim::Vec3& p_GB_G, const Eigen::Quaterniond& q_GB,
                        const std::vector<double>& joint_pos_rad) {
  const mjModel* m = model_->get();
  mj_resetData(m, data_);
  std::fill(actuator_state_.begin(), actuator_state_.end(), 0.0);
  const int base = m->jnt_qposadr[m->body_jntadr[model_->base_body()]];
  for (int k = 0; k < 3; ++k) data_->qpos[base + k] = p_GB_G[k];
  data_->qpos[base + 3] = q_GB.w();
  data_->qpos[base + 4] = q_GB.x();
  data_->qpos[base + 5] = q_GB.y();
  data_->qpos[base + 6] = q_GB.z();
  for (int dof = 0; dof < robot_->num_dofs(); ++dof) {
    const double q_default = robot_->default_joint_pos_rad[robot_->dof_joint[dof]];
    data_->qpos[model_->qpos_of_dof(dof)] = joint_pos_rad.empty() ? q_default : joint_pos_rad[dof];
    target_rad_[robot_->dof_joint[dof]] = q_default;
  }
  mj_forward(m, data_);
}

void MujocoRobot::SetAction(const double* action) {
  for (int dof = 0; dof < robot_->num_dofs(); ++dof) {
    const int joint = robot_->dof_joint[dof];
    target_rad_[joint] =
        robot_->default_joint_pos_rad[joint] + robot_->config.action_scale * action[dof];
  }
}

void MujocoRobot::StepPhysics(int num_steps) {
  for (int k = 0; k < num_steps; ++k) {
    SetDriveTorques(*model_, *robot_, target_rad_.data(), actuator_state_, data_);
    mj_step(model_->get(), data_);
  }
}

sim::Vec3 MujocoRobot::p_GB_G() const {
  const double* x = data_->xpos + 3 * model_->base_body();
  return sim::Vec3(x[0], x[1], x[2]);
}

sim::Vec3 MujocoRobot::p_GCm_G() const {
  const double* c = data_->subtree_com + 3 * model_->base_body();
  return sim::Vec3(c[0], c[1], c[2]);
}

double MujocoRobot::joint_pos_rad(int dof) const { return data_->qpos[model_->qpos_of_dof(dof)]; }

double MujocoRobot::total_mass_kg() const { return mj_getTotalmass(model_->get()); }

}  // namespace mtac::mjsim
