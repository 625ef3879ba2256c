#pragma once
// `mtac play`: runs a trained policy with a fixed command for a number of episodes (robots in
// parallel, no noise or pushes), writes their rollouts (schema "mtac.rollout") and a gait diagram,
// and measures tracking, falls and swing times.

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "core/provenance.h"

namespace mtac::stages {

struct PlayOptions {
  std::filesystem::path policy;
  std::string terrain = "plane";                    // a terrain file, or "plane"
  std::array<double, 3> command = {1.0, 0.0, 0.0};  // v_x (m/s), v_y (m/s), yaw rate (rad/s)
  // When set, the yaw rate follows legged_gym's heading controller toward this heading (rad, G)
  // instead of command[2], as in training with heading commands.
  std::optional<double> heading_rad;
  double duration_s = 10.0;
  int num_episodes = 20;
  uint64_t seed = 1;
  int course = -1;            // start at this course of the terrain file (-1: tile origins)
  std::filesystem::path out;  // rollout file
  std::optional<std::filesystem::path> gait_plot;  // PNG gait diagram of episode 0
  int num_threads = 2;
  std::string engine = "simbody";  // or "mujoco" (the sim-to-sim check; eval::TrialConfig::engine)
};

struct PlaySummary {
  int num_episodes = 0;
  int num_falls = 0;
  double mean_abs_vx_error_mps = 0.0;   // over the live steps of every episode (until a fall)
  double mean_lin_vel_error_mps = 0.0;  // |cmd_xy - v_xy|, same steps
  double mean_abs_yaw_rate_error_rad_per_s = 0.0;
  // Lift-off to touch-down of each foot, over the episodes that did not fall.
  double mean_swing_time_s = 0.0;
  double touchdowns_per_foot_per_s = 0.0;
  // The feet-air-time reward's own figures, over the same live steps as the velocity
  // errors: t_air at its first contacts (legged_gym's filtered contact: a one-step gap in contact
  // is no swing, and a foot's first landing after the reset counts) and its unscaled term, the sum
  // of (t_air - feet_air_time_target_s) over those contacts per robot and second (positive when
  // the swings are longer than the target; the reward masks it for commands below 0.1 m/s).
  double mean_touchdown_air_time_s = 0.0;
  double feet_air_time_term_per_s = 0.0;
  double mean_distance_m = 0.0;  // planar distance from the start
};

PlaySummary RunPlay(const PlayOptions& options);

// The provenance header of the rollout file of `options`: its config is the options that decide
// the result (not the thread count), so `mtac play` can skip an up-to-date file.
ArtifactHeader PlayHeader(const PlayOptions& options);

}  // namespace mtac::stages
