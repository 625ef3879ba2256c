#include "env/terrain_curriculum.h"

#include <algorithm>

namespace mtac::env {

CurriculumOutcome UpdateTerrainLevel(int level, double distance_m, double command_xy_mps,
                                     double episode_length_s, double tile_length_m, int num_levels,
                                     Rng& rng) {
  CurriculumOutcome out;
  out.promoted = distance_m > tile_length_m / 2.0;
  out.demoted = !out.promoted && distance_m < command_xy_mps * episode_length_s * 0.5;
  int next = level + (out.promoted ? 1 : 0) - (out.demoted ? 1 : 0);
  if (next >= num_levels)
    next = static_cast<int>(rng.UniformInt(0, num_levels - 1));
  else
    next = std::max(next, 0);
  out.level = next;
  return out;
}

}  // namespace mtac::env
