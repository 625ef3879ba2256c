#pragma once
// legged_gym's ANYmal C actuator network (docs/simulation.md, "Actuator"; docs/previous_work.md,
// section 2.3): a model of the series-elastic drive learnt from the real robot. Per joint and
// physics step it maps (position error q* - q, joint velocity) to the joint torque through a
// 2-layer LSTM of 8 units and a linear output, carrying the LSTM's hidden and cell states from
// step to step. The weights (constant, shared by all joints and robots) are loaded from the text
// file that scripts/export_actuator_network.py writes; the states are per-robot data
// (RobotData::actuator_state). Plain C++17, as the Simbody translation units include it.

#include <array>
#include <string>

namespace mtac::sim {

class ActuatorNetwork {
 public:
  static constexpr int kHidden = 8;
  static constexpr int kGates = 4 * kHidden;  // PyTorch's order: input, forget, cell, output
  // One joint's state: h_1, c_1, h_2, c_2 (8 each); zero at an episode's start.
  static constexpr int kStateSize = 4 * kHidden;

  // Reads the weights file; throws mtac::Error naming `path` and the key when a value is missing
  // or has the wrong shape.
  static ActuatorNetwork Load(const std::string& path);

  // Advances one joint by one physics step: returns the torque in N m and updates `state`
  // (kStateSize values).
  double Step(double position_error_rad, double joint_vel_rad_per_s, double* state) const;

  const std::string& source_sha256() const { return source_sha256_; }

 private:
  template <int kIn>
  using Weights = std::array<std::array<double, kIn>, kGates>;  // row r: gate r's inputs
  std::array<double, 2> in_scale_{};
  double out_scale_ = 0.0;
  Weights<2> w_ih_1_{};
  Weights<kHidden> w_hh_1_{}, w_ih_2_{}, w_hh_2_{};
  std::array<double, kGates> b_1_{}, b_2_{};  // b_ih + b_hh of each layer
  std::array<double, kHidden> w_out_{};
  double b_out_ = 0.0;
  std::string source_sha256_;
};

}  // namespace mtac::sim
