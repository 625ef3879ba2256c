#pragma once
// The high-level policy's observation, built from the experts' own (scaled, 48-value blind)
// observation row so both levels see the same quantities with the same scales
// (env/observations.h layout):
//   "paper":      [0, 12) v_GB_B, w_GB_B, g_B, command; [12, 12 + 2n) joint positions and
//                 velocities (36 values for n = 12 joints);
//   "compact_15": [0, 12) as above, then a one-hot of the previously active expert (all zero at
//                 an episode start): 15 values with three experts;
//   "paper_history": "paper", then num_history_samples() earlier joint position and velocity
//                 rows (2n values each, the most recent first), supplied by the caller;
// then, with height_samples, height_grid_x * height_grid_y terrain samples around the base.

#include <span>

#include <Eigen/Core>

#include "hrl/controller_config.h"
#include "terrain/heightfield.h"

namespace mtac::hrl {

class HighLevelObservation {
 public:
  // `num_dofs` and `low_observation_size` describe the experts' observation.
  // `dt_s`: the control period (for the history's spacing).
  HighLevelObservation(const ControllerConfig& config, int num_dofs, int low_observation_size,
                       int num_experts, double dt_s);
  int size() const { return size_; }
  int num_height_samples() const { return num_height_samples_; }
  // "paper_history": the earlier rows, history.duration_s / history.interval_s; 0 otherwise.
  int num_history_samples() const { return num_history_samples_; }
  // Control steps between two history rows (history.interval_s / dt, at least 1).
  int history_interval_steps() const { return history_interval_steps_; }

  // Writes the observation (size()) of one robot. `previous_expert` is -1 at an episode start;
  // `heightfield` is needed only with height samples (null means flat ground at z = 0);
  // `history` holds num_history_samples() x 2n values ("paper_history"; empty otherwise).
  void Build(std::span<const float> low_observation, std::span<const float> history,
             int previous_expert, const Eigen::Vector3d& p_GB_G, double yaw_rad,
             const terrain::Heightfield* heightfield, std::span<float> out) const;

 private:
  ControllerConfig config_;
  int num_dofs_ = 0;
  int num_experts_ = 0;
  int num_height_samples_ = 0;
  int num_history_samples_ = 0;
  int history_interval_steps_ = 1;
  int size_ = 0;
};

}  // namespace mtac::hrl
