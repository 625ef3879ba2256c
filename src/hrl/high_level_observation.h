#pragma once
// The high-level policy's observation, built from the experts' own (scaled, 48-value blind)
// observation row so both levels see the same quantities with the same scales
// (env/observations.h layout):
//   "paper":      [0, 12) v_GB_B, w_GB_B, g_B, command; [12, 12 + 2n) joint positions and
//                 velocities (36 values for n = 12 joints);
//   "compact_15": [0, 12) as above, then a one-hot of the previously active expert (all zero at
//                 an episode start): 15 values with three experts;
// then, with height_samples, height_grid_x * height_grid_y terrain samples around the base.

#include <span>

#include <Eigen/Core>

#include "hrl/controller_config.h"
#include "terrain/heightfield.h"

namespace mtac::hrl {

class HighLevelObservation {
 public:
  // `num_dofs` and `low_observation_size` describe the experts' observation.
  HighLevelObservation(const ControllerConfig& config, int num_dofs, int low_observation_size,
                       int num_experts);
  int size() const { return size_; }
  int num_height_samples() const { return num_height_samples_; }

  // Writes the observation (size()) of one robot. `previous_expert` is -1 at an episode start;
  // `heightfield` is needed only with height samples (null means flat ground at z = 0).
  void Build(std::span<const float> low_observation, int previous_expert,
             const Eigen::Vector3d& p_GB_G, double yaw_rad, const terrain::Heightfield* heightfield,
             std::span<float> out) const;

 private:
  ControllerConfig config_;
  int num_dofs_ = 0;
  int num_experts_ = 0;
  int num_height_samples_ = 0;
  int size_ = 0;
};

}  // namespace mtac::hrl
