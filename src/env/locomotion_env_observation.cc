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
    // Grid points rotated by the base yaw only and offset by the base position
    // (docs/previous_work.md, section 1.8); heights are the bilinear surface (legged_gym takes
    // the lowest of three vertices).
    const Eigen::Vector3d p = sim::p_GB_G(d);
    const Eigen::Vector3d forward = R_GB.col(0);
    const double yaw = std::atan2(forward.y(), forward.x());
    const double c = std::cos(yaw), s = std::sin(yaw);
    const terrain::Heightfield& field = terrain_ ? terrain_->heightfield : plane_;
    double* h = height_scratch_.data();
    for (double x : config_.observations.measured_points_x_m)
      for (double y : config_.observations.measured_points_y_m)
        *h++ = terrain::HeightAt(field, p.x() + c * x - s * y, p.y() + s * x + c * y);
    WriteHeightObservation(config_.observations, p.z(), height_scratch_, r.rng,
                           row.subspan(proprio));
  }
}

}  // namespace mtac::env
