#include "sim/robot_data.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace mtac::sim {

RobotData MakeRobotData(const RobotModel& model) {
  RobotData d;
  d.q.assign(model.nq, 0.0);
  d.u.assign(model.nu, 0.0);
  d.joint_target_rad = model.default_joint_pos_rad;
  if (model.actuator_network)
    d.actuator_state.assign(model.num_joints * ActuatorNetwork::kStateSize, 0.0);
  d.joint_torque_Nm.assign(model.num_joints, 0.0);
  d.friction = model.config.contact.friction;
  d.delassus.resize(0, 0);
  d.body_contact_force_G.assign(model.num_bodies(), Vec3::Zero());
  d.foot_contact_force_G.assign(model.num_feet(), Vec3::Zero());
  d.p_GF_G.assign(model.num_feet(), Vec3::Zero());
  d.was_touching.assign(model.num_contact_slots(), 0);
  SetInitialState(model, InitialState{}, d);
  return d;
}

void SetAction(const RobotModel& model, const double* action, RobotData& data) {
  const double scale = model.config.action_scale;
  for (int dof = 0; dof < model.num_dofs(); ++dof) {
    const int j = model.dof_joint[dof];
    data.joint_target_rad[j] = model.default_joint_pos_rad[j] + scale * action[dof];
  }
}

void SetInitialState(const RobotModel& model, const InitialState& s, RobotData& data) {
  const int n = model.num_dofs();
  if (!s.joint_pos_rad.empty() && static_cast<int>(s.joint_pos_rad.size()) != n)
    throw Error("initial state: expected " + std::to_string(n) + " joint positions, got " +
                std::to_string(s.joint_pos_rad.size()));
  if (!s.joint_vel_rad_per_s.empty() && static_cast<int>(s.joint_vel_rad_per_s.size()) != n)
    throw Error("initial state: expected " + std::to_string(n) + " joint velocities, got " +
                std::to_string(s.joint_vel_rad_per_s.size()));
  const Eigen::Quaterniond q = s.q_GB.normalized();
  data.q_initial.assign(model.nq, 0.0);
  data.u_initial.assign(model.nu, 0.0);
  data.q_initial[0] = q.w();
  data.q_initial[1] = q.x();
  data.q_initial[2] = q.y();
  data.q_initial[3] = q.z();
  for (int i = 0; i < 3; ++i) {
    data.q_initial[4 + i] = s.p_GB_G[i];
    data.u_initial[i] = s.w_GB_G[i];
    data.u_initial[3 + i] = s.v_GB_G[i];
  }
  for (int dof = 0; dof < n; ++dof) {
    const int j = model.dof_joint[dof];
    data.q_initial[RobotModel::kQBase + j] =
        s.joint_pos_rad.empty() ? model.default_joint_pos_rad[j] : s.joint_pos_rad[dof];
    data.u_initial[RobotModel::kUBase + j] =
        s.joint_vel_rad_per_s.empty() ? 0.0 : s.joint_vel_rad_per_s[dof];
  }
  ResetRobot(model, data);
}

void ResetRobot(const RobotModel& model, RobotData& data) {
  data.q = data.q_initial;
  data.u = data.u_initial;
  data.joint_target_rad = model.default_joint_pos_rad;
  std::fill(data.actuator_state.begin(), data.actuator_state.end(), 0.0);
  std::fill(data.joint_torque_Nm.begin(), data.joint_torque_Nm.end(), 0.0);
  data.time_s = 0.0;
  data.num_steps = 0;
  data.num_cached_points = 0;
  data.delassus_age = 1 << 30;
  data.num_touching_points = 0;
  std::fill(data.was_touching.begin(), data.was_touching.end(), 0);
  for (auto& f : data.body_contact_force_G) f.setZero();
  for (auto& f : data.foot_contact_force_G) f.setZero();
  for (auto& p : data.p_GF_G) p.setZero();
}

}  // namespace mtac::sim
