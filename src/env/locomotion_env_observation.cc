// LocomotionEnv's observations (docs/previous_work.md, section 2.2): proprioception and, when
// config asks for them, terrain heights around the base; and the joint readings they and the
// rewards use (ReadJointState).
#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

#include "env/locomotion_env.h"

namespace mtac::env {

void LocomotionEnv::GetObservations(std::span<float> observations) const {
  std::copy(observations_.begin(), observations_.end(), observations.begin());
}

void LocomotionEnv::WriteObservation(int i, std::span<float> row) {
  Robot& r = robots_[i];
  const sim::RobotData& d = batch_.data(i);
  const Eigen::Matrix3d R_GB = sim::q_GB(d).normalized().toRotationMatrix();
  ProprioceptiveInputs in;
  std::tie(in.v_GB_B, in.w_GB_B) = sim::BaseTwistInBase(d, R_GB).pair();
  in.g_B = R_GB.transpose() * Eigen::Vector3d(0, 0, -1);
  in.command = r.command;
  in.joint_pos_minus_default_rad = r.joint_pos_rel;
  in.joint_vel_rad_per_s = r.joint_vel;
  in.last_action = r.action;  // the action just applied becomes the "previous action"
  const int proprio = ProprioceptiveSize(num_dofs_);
  WriteProprioceptiveObservation(config_.observations, in, r.rng, row.first(proprio));
  if (config_.observations.measure_heights) {
    const terrain::Heightfield& field = terrain_ ? terrain_->heightfield : plane_;
    MeasureHeights(config_.observations, field, sim::p_GB_G(d), R_GB, height_scratch_);
    const double base_z_m = sim::p_GB_G(d).z();
    WriteHeightObservation(config_.observations, base_z_m, height_scratch_, r.rng,
                           row.subspan(proprio));
  }
}

void LocomotionEnv::ReadJointState(int i) {
  Robot& r = robots_[i];
  const sim::RobotData& d = batch_.data(i);
  const sim::SimConfig& sc = model_->config;
  for (int k = 0; k < num_dofs_; ++k) {
    const double q = sim::JointPos(*model_, d, k);
    const double qd = sim::JointVel(*model_, d, k);
    r.joint_pos_rel[k] = q - sc.default_joint_pos_rad[k];
    r.joint_vel[k] = qd;
    const int joint = model_->dof_joint[k];
    // The network's torque is the one its last physics step applied (legged_gym's self.torques);
    // the PD's is read at the new state, as mtac has always read it for the torque penalties.
    r.torque_Nm[k] = model_->actuator_network
                         ? d.joint_torque_Nm[joint]
                         : std::clamp(sc.kp_Nm_per_rad * (d.joint_target_rad[joint] - q) -
                                          sc.kd_Nms_per_rad * qd,
                                      -sc.torque_limit_Nm, sc.torque_limit_Nm);
  }
}

}  // namespace mtac::env
