#pragma once
// legged_gym's game-inspired terrain curriculum (docs/previous_work.md, section 1.7), applied to
// a robot whose episode just ended: promoted past half a tile, demoted when it walked less than
// half the commanded distance, re-sampled uniformly once past the top level.

#include "core/rng.h"

namespace mtac::env {

struct CurriculumOutcome {
  int level = 0;
  bool promoted = false;
  bool demoted = false;
};

// distance_m: planar distance from the tile origin at the episode's end; command_xy_mps: norm of
// the planar command at the end; num_levels: rows of the terrain grid.
CurriculumOutcome UpdateTerrainLevel(int level, double distance_m, double command_xy_mps,
                                     double episode_length_s, double tile_length_m, int num_levels,
                                     Rng& rng);

}  // namespace mtac::env
