// LocomotionEnv's observations (docs/previous_work.md, section 2.2): proprioception and, when
// config asks for them, terrain heights around the base.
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

}  // namespace mtac::env
