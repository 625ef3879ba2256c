#pragma once
// The proprioceptive observation of docs/previous_work.md, section 2.2, with its scales, uniform
// noise and clip:
//   [0, 3)   v_GB_B * lin_vel           [3, 6)  w_GB_B * ang_vel     [6, 9) g_B (projected gravity)
//   [9, 12)  (cmd v_x, v_y) * lin_vel, cmd yaw rate * ang_vel
//   [12, 12 + n)      (q - q_default) * dof_pos
//   [12 + n, 12 + 2n) qd * dof_vel
//   [12 + 2n, 12 + 3n) previous action (unscaled)
// then, for perceptive variants, clip(z_base - 0.5 - h, -1, 1) * height_measurements per sample.
// Noise is uniform in [-1, 1] * noise_level * level_i * scale_i, added after scaling.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/config.h"
#include "core/rng.h"
#include "env/commands.h"
#include "terrain/heightfield.h"

namespace mtac::env {

struct ObservationScales {
  double lin_vel = 2.0;
  double ang_vel = 0.25;
  double dof_pos = 1.0;
  double dof_vel = 0.05;
  double height_measurements = 5.0;
  template <class V>
  void Visit(V& v) {
    v("lin_vel", lin_vel);
    v("ang_vel", ang_vel);
    v("dof_pos", dof_pos);
    v("dof_vel", dof_vel);
    v("height_measurements", height_measurements);
  }
};

struct ObservationNoise {
  bool add_noise = true;
  double noise_level = 1.0;
  double lin_vel = 0.1;
  double ang_vel = 0.2;
  double gravity = 0.05;
  double dof_pos = 0.01;
  double dof_vel = 1.5;
  double height_measurements = 0.1;
  template <class V>
  void Visit(V& v) {
    v("add_noise", add_noise);
    v("noise_level", noise_level, config::Check::NonNegative());
    v("lin_vel", lin_vel, config::Check::NonNegative());
    v("ang_vel", ang_vel, config::Check::NonNegative());
    v("gravity", gravity, config::Check::NonNegative());
    v("dof_pos", dof_pos, config::Check::NonNegative());
    v("dof_vel", dof_vel, config::Check::NonNegative());
    v("height_measurements", height_measurements, config::Check::NonNegative());
  }
};

struct ObservationConfig {
  ObservationScales scales;
  ObservationNoise noise;
  double clip_observations = 100.0;
  // Perceptive variant: terrain heights on the grid measured_points_x_m x measured_points_y_m in
  // the base's yaw frame (legged_gym: 17 x 11 = 187 points), appended after the 48 values.
  bool measure_heights = false;
  std::vector<double> measured_points_x_m = {-0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0,
                                             0.1,  0.2,  0.3,  0.4,  0.5,  0.6,  0.7,  0.8};
  std::vector<double> measured_points_y_m = {-0.5, -0.4, -0.3, -0.2, -0.1, 0.0,
                                             0.1,  0.2,  0.3,  0.4,  0.5};
  template <class V>
  void Visit(V& v) {
    v("scales", scales);
    v("noise", noise);
    v("clip_observations", clip_observations, config::Check::Positive());
    v("measure_heights", measure_heights);
    v("measured_points_x_m", measured_points_x_m);
    v("measured_points_y_m", measured_points_y_m);
  }
  int num_height_points() const {
    return measure_heights
               ? static_cast<int>(measured_points_x_m.size() * measured_points_y_m.size())
               : 0;
  }
};

// Size of the proprioceptive part for n joints: 12 + 3 n (48 for ANYmal C).
inline int ProprioceptiveSize(int num_dofs) { return 12 + 3 * num_dofs; }

struct ProprioceptiveInputs {
  Eigen::Vector3d v_GB_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_GB_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d g_B = Eigen::Vector3d(0, 0, -1);
  Command command;
  std::span<const double> joint_pos_minus_default_rad;  // (n)
  std::span<const double> joint_vel_rad_per_s;          // (n)
  std::span<const float> last_action;                   // (n)
};

// Writes the proprioceptive observation into out (ProprioceptiveSize(n) values). `rng` draws the
// noise when config.noise.add_noise is on.
void WriteProprioceptiveObservation(const ObservationConfig& config, const ProprioceptiveInputs& in,
                                    Rng& rng, std::span<float> out);

// The terrain heights of the scan (config.measured_points_x_m outer, _y_m inner, in the base's
// yaw frame: the points turn with the base's heading only, not its roll or pitch, and are offset
// by its position) as legged_gym measures them (terrain::MeasuredHeightAt), into
// ground_height_m (num_height_points() values); with a non-empty xy_G, also each point's world x
// and y (2 values per point: the replay page draws them).
void MeasureHeights(const ObservationConfig& config, const terrain::Heightfield& field,
                    const Eigen::Vector3d& p_GB_G, const Eigen::Matrix3d& R_GB,
                    std::span<double> ground_height_m, std::span<double> xy_G = {});

// Appends height samples: out[i] = clip(base_z - 0.5 - ground_height[i], -1, 1) * scale (+ noise).
void WriteHeightObservation(const ObservationConfig& config, double base_z_m,
                            std::span<const double> ground_height_m, Rng& rng,
                            std::span<float> out);

}  // namespace mtac::env
