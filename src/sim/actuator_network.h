#pragma once
// legged_gym's ANYmal C actuator network (docs/simulation.md, "Actuator"; docs/previous_work.md,
// section 2.3): a model of the series-elastic drive learnt from the real robot. Per joint and
// physics step it maps (position error q* - q, joint velocity) to the joint torque through a
// 2-layer LSTM of 8 units and a linear output, carrying the LSTM's hidden and cell states from
// step to step. The weights (constant, shared by all joints and robots) are loaded from the text
// file that scripts/export_actuator_network.py writes; the states are per-robot data
// (RobotData::actuator_state). All joints of a robot advance together, vectorised across them.
// Plain C++17, as the Simbody translation units include it.

#include <string>

#include <Eigen/Core>

namespace mtac::sim {

class ActuatorNetwork {
 public:
  static constexpr int kHidden = 8;
  static constexpr int kGates = 4 * kHidden;  // PyTorch's order: input, forget, cell, output
  // One joint's share of the state: h_1, c_1, h_2, c_2 (8 each); zero at an episode's start.
  static constexpr int kStateSize = 4 * kHidden;
  static constexpr int kMaxJoints = 42;  // sim::kMaxCoordinates - 6

  // Reads the weights file; throws mtac::Error naming `path` and the key when a value is missing
  // or has the wrong shape.
  static ActuatorNetwork Load(const std::string& path);

  // Advances `num_joints` joints by one physics step: torque_Nm[j] from position_error_rad[j]
  // (q* - q) and joint_vel_rad_per_s[j]. `state` holds num_joints x kStateSize values: h_1 of
  // every joint (8 per joint, joint after joint), then c_1, h_2 and c_2 likewise.
  void Step(int num_joints, const double* position_error_rad, const double* joint_vel_rad_per_s,
            double* state, double* torque_Nm) const;

  const std::string& source_sha256() const { return source_sha256_; }

 private:
  Eigen::Vector2d in_scale_;
  double out_scale_ = 0.0;
  Eigen::Matrix<double, kGates, 2> w_ih_1_;
  Eigen::Matrix<double, kGates, kHidden> w_hh_1_, w_ih_2_, w_hh_2_;
  Eigen::Matrix<double, kGates, 1> b_1_, b_2_;  // b_ih + b_hh of each layer
  Eigen::Matrix<double, 1, kHidden> w_out_;
  double b_out_ = 0.0;
  std::string source_sha256_;
};

}  // namespace mtac::sim
