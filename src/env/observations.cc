#include "env/observations.h"

#include <algorithm>
#include <cmath>

namespace mtac::env {
namespace {

// Writes value * scale + noise, clipped, and advances `i`.
struct Writer {
  const ObservationConfig& config;
  Rng& rng;
  std::span<float> out;
  size_t i = 0;
  void Put(double value, double scale, double noise_level) {
    double v = value * scale;
    if (config.noise.add_noise && noise_level > 0.0)
      v += rng.Uniform(-1.0, 1.0) * config.noise.noise_level * noise_level * scale;
    out[i++] =
        static_cast<float>(std::clamp(v, -config.clip_observations, config.clip_observations));
  }
};

}  // namespace

void WriteProprioceptiveObservation(const ObservationConfig& config, const ProprioceptiveInputs& in,
                                    Rng& rng, std::span<float> out) {
  const ObservationScales& s = config.scales;
  const ObservationNoise& n = config.noise;
  Writer w{config, rng, out};
  for (int k = 0; k < 3; ++k) w.Put(in.v_GB_B[k], s.lin_vel, n.lin_vel);
  for (int k = 0; k < 3; ++k) w.Put(in.w_GB_B[k], s.ang_vel, n.ang_vel);
  for (int k = 0; k < 3; ++k) w.Put(in.g_B[k], 1.0, n.gravity);
  w.Put(in.command.lin_vel_x_mps, s.lin_vel, 0.0);
  w.Put(in.command.lin_vel_y_mps, s.lin_vel, 0.0);
  w.Put(in.command.ang_vel_yaw_rad_per_s, s.ang_vel, 0.0);
  for (double q : in.joint_pos_minus_default_rad) w.Put(q, s.dof_pos, n.dof_pos);
  for (double qd : in.joint_vel_rad_per_s) w.Put(qd, s.dof_vel, n.dof_vel);
  for (float a : in.last_action) w.Put(a, 1.0, 0.0);
}

void MeasureHeights(const ObservationConfig& config, const terrain::Heightfield& field,
                    const Eigen::Vector3d& p_GB_G, const Eigen::Matrix3d& R_GB,
                    std::span<double> ground_height_m, std::span<double> xy_G) {
  const double yaw = std::atan2(R_GB(1, 0), R_GB(0, 0));  // heading of the base's x axis
  const double c = std::cos(yaw), s = std::sin(yaw);
  size_t k = 0;
  for (double x : config.measured_points_x_m)
    for (double y : config.measured_points_y_m) {
      const double x_G = p_GB_G.x() + c * x - s * y, y_G = p_GB_G.y() + s * x + c * y;
      if (!xy_G.empty()) xy_G[2 * k] = x_G, xy_G[2 * k + 1] = y_G;
      ground_height_m[k++] = terrain::MeasuredHeightAt(field, x_G, y_G);
    }
}

void WriteHeightObservation(const ObservationConfig& config, double base_z_m,
                            std::span<const double> ground_height_m, Rng& rng,
                            std::span<float> out) {
  Writer w{config, rng, out};
  for (double h : ground_height_m)
    w.Put(std::clamp(base_z_m - 0.5 - h, -1.0, 1.0), config.scales.height_measurements,
          config.noise.height_measurements);
}

}  // namespace mtac::env
