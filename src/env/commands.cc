#include "env/commands.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mtac::env {

Command SampleCommand(const CommandConfig& c, Rng& rng) {
  Command cmd;
  cmd.lin_vel_x_mps = rng.Uniform(c.lin_vel_x_mps[0], c.lin_vel_x_mps[1]);
  cmd.lin_vel_y_mps = rng.Uniform(c.lin_vel_y_mps[0], c.lin_vel_y_mps[1]);
  if (c.heading_command)
    cmd.heading_rad = rng.Uniform(c.heading_rad[0], c.heading_rad[1]);
  else
    cmd.ang_vel_yaw_rad_per_s = rng.Uniform(c.ang_vel_yaw_rad_per_s[0], c.ang_vel_yaw_rad_per_s[1]);
  if (std::hypot(cmd.lin_vel_x_mps, cmd.lin_vel_y_mps) <= c.small_command_threshold_mps) {
    cmd.lin_vel_x_mps = 0.0;
    cmd.lin_vel_y_mps = 0.0;
  }
  return cmd;
}

double WrapToPi(double angle_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad + std::numbers::pi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - std::numbers::pi;
}

double HeadingYawRate(double heading_rad, double yaw_rad, double gain) {
  return std::clamp(gain * WrapToPi(heading_rad - yaw_rad), -1.0, 1.0);
}

}  // namespace mtac::env
