#pragma once
// Velocity commands (docs/previous_work.md, section 2.4): forward and lateral velocity and yaw
// rate (or a heading turned into a yaw rate), drawn uniformly from config ranges and resampled
// every resampling_time_s; planar commands of norm <= small_command_threshold_mps are zeroed.

#include <array>

#include "core/config.h"
#include "core/rng.h"

namespace mtac::env {

using config::Check;

struct CommandConfig {
  std::array<double, 2> lin_vel_x_mps = {-1.0, 1.0};
  std::array<double, 2> lin_vel_y_mps = {-1.0, 1.0};
  std::array<double, 2> ang_vel_yaw_rad_per_s = {-1.0, 1.0};
  std::array<double, 2> heading_rad = {-3.14, 3.14};
  bool heading_command = true;  // yaw rate from the heading error (rough config)
  double heading_gain = 0.5;    // yaw rate = clip(gain * wrap(heading - yaw), +-1)
  double resampling_time_s = 10.0;
  double small_command_threshold_mps = 0.2;
  template <class V>
  void Visit(V& v) {
    v("lin_vel_x_mps", lin_vel_x_mps, config::Check().MinMax());
    v("lin_vel_y_mps", lin_vel_y_mps, config::Check().MinMax());
    v("ang_vel_yaw_rad_per_s", ang_vel_yaw_rad_per_s, config::Check().MinMax());
    v("heading_rad", heading_rad, config::Check().MinMax());
    v("heading_command", heading_command);
    v("heading_gain", heading_gain, Check::NonNegative());
    v("resampling_time_s", resampling_time_s, Check::Positive());
    v("small_command_threshold_mps", small_command_threshold_mps, Check::NonNegative());
  }
};

// A command in the yaw-aligned base frame: v_x, v_y (m/s), yaw rate (rad/s), and the target
// heading (rad, used only in heading mode).
struct Command {
  double lin_vel_x_mps = 0.0;
  double lin_vel_y_mps = 0.0;
  double ang_vel_yaw_rad_per_s = 0.0;
  double heading_rad = 0.0;
};

// Draws a command; zeroes the planar part when its norm is at most the threshold.
Command SampleCommand(const CommandConfig& config, Rng& rng);

// legged_gym's heading controller: clip(gain * wrap_to_pi(heading - yaw), -1, 1).
double HeadingYawRate(double heading_rad, double yaw_rad, double gain);

// Angle wrapped to [-pi, pi).
double WrapToPi(double angle_rad);

}  // namespace mtac::env
