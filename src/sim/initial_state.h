#pragma once
// Randomised initial states as the previous work resets robots (docs/previous_work.md,
// section 2.5): joint angles q_default x U(0.5, 1.5) per joint (so zero defaults stay zero),
// joint rates 0, base at origin + (U(-1, 1), U(-1, 1), 0.6) m with identity orientation, and each
// of the six base velocity components (linear and angular, world frame) ~ U(-0.5, 0.5).

#include "core/rng.h"
#include "sim/robot_data.h"

namespace mtac::sim {

struct InitialStateRandomisation {
  double joint_pos_scale_min = 0.5;  // q = q_default * U(min, max)
  double joint_pos_scale_max = 1.5;
  double spawn_half_range_m = 1.0;        // x, y offset ~ U(-r, r)
  double spawn_height_m = 0.6;            // above the spawn origin
  double base_velocity_half_range = 0.5;  // m/s and rad/s
};

// Draws one initial state around `origin_G` (a spawn point on the terrain) from `rng`.
InitialState SampleInitialState(const RobotModel& model, const Vec3& origin_G, Rng& rng,
                                const InitialStateRandomisation& params = {});

}  // namespace mtac::sim
