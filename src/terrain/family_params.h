#pragma once
// Parameters of each terrain family as functions of difficulty d in [0, 1]. Defaults are the
// previous work's (legged_gym make_terrain, docs/previous_work.md, section 1.3); `bumps` is the
// paper's bumpy terrain, whose bump height range grows with difficulty.

#include <string>
#include <vector>

#include "core/config.h"

namespace mtac::terrain {

using config::Check;

// value(d) = base + per_difficulty * d
struct LinearInDifficulty {
  double base = 0.0;
  double per_difficulty = 0.0;
  double At(double d) const { return base + per_difficulty * d; }
  template <class V>
  void Visit(V& v) {
    v("base", base);
    v("per_difficulty", per_difficulty);
  }
};

struct SlopeParams {                   // slope_pyramid (centre high), slope_pit (centre low)
  LinearInDifficulty slope{0.0, 0.4};  // rise over run at the steepest line
  double platform_size_m = 3.0;
  template <class V>
  void Visit(V& v) {
    v("slope", slope);
    v("platform_size_m", platform_size_m, Check::NonNegative());
  }
};

struct RandomUniformParams {         // the bump field shared by rough_slope and bumps
  double step_m = 0.005;             // height quantum of the bumps
  double downsampled_scale_m = 0.2;  // spacing of the random coarse grid
  template <class V>
  void Visit(V& v) {
    v("step_m", step_m, Check::Positive());
    v("downsampled_scale_m", downsampled_scale_m, Check::Positive());
  }
};

struct RoughSlopeParams {  // legged_gym's rough slope = the release's "uneven": slope + fixed noise
  LinearInDifficulty slope{0.0, 0.4};
  double platform_size_m = 3.0;
  double noise_height_m = 0.05;  // bumps in [-noise_height_m, +noise_height_m]
  RandomUniformParams noise;
  template <class V>
  void Visit(V& v) {
    v("slope", slope);
    v("platform_size_m", platform_size_m, Check::NonNegative());
    v("noise_height_m", noise_height_m, Check::NonNegative());
    v("noise", noise);
  }
};

struct BumpsParams {  // the paper's bumpy terrain: bump range grows with difficulty
  LinearInDifficulty max_height_m{0.02, 0.08};  // bumps in [-max, +max]
  LinearInDifficulty slope{0.0, 0.0};           // optional hills under the bumps
  double platform_size_m = 3.0;
  RandomUniformParams noise;
  template <class V>
  void Visit(V& v) {
    v("max_height_m", max_height_m);
    v("slope", slope);
    v("platform_size_m", platform_size_m, Check::NonNegative());
    v("noise", noise);
  }
};

struct StairsParams {  // stairs_pyramid (centre high), stairs_pit (centre low)
  LinearInDifficulty step_height_m{0.05, 0.18};
  double step_width_m = 0.31;  // truncated to whole pixels (0.30 m at 0.1 m cells)
  double platform_size_m = 3.0;
  template <class V>
  void Visit(V& v) {
    v("step_height_m", step_height_m);
    v("step_width_m", step_width_m, Check::Positive());
    v("platform_size_m", platform_size_m, Check::NonNegative());
  }
};

struct DiscreteObstaclesParams {  // the paper's "steps": random rectangular blocks
  LinearInDifficulty height_m{0.05, 0.2};
  double min_size_m = 1.0;
  double max_size_m = 2.0;
  int num_rects = 20;
  double platform_size_m = 3.0;
  template <class V>
  void Visit(V& v) {
    v("height_m", height_m);
    v("min_size_m", min_size_m, Check::Positive());
    v("max_size_m", max_size_m, Check::Positive());
    v("num_rects", num_rects, Check::Range(0, 100000));
    v("platform_size_m", platform_size_m, Check::NonNegative());
  }
};

struct SteppingStonesParams {  // size = size_scale_m * (size_offset - d)
  double size_scale_m = 1.5;
  double size_offset = 1.05;
  double distance_m = 0.1;           // hole width for d > 0
  double distance_at_zero_m = 0.05;  // hole width at d = 0
  double max_height_m = 0.0;
  double platform_size_m = 4.0;
  double depth_m = -10.0;
  template <class V>
  void Visit(V& v) {
    v("size_scale_m", size_scale_m, Check::Positive());
    v("size_offset", size_offset);
    v("distance_m", distance_m, Check::NonNegative());
    v("distance_at_zero_m", distance_at_zero_m, Check::NonNegative());
    v("max_height_m", max_height_m, Check::NonNegative());
    v("platform_size_m", platform_size_m, Check::NonNegative());
    v("depth_m", depth_m);
  }
};

struct GapParams {
  LinearInDifficulty gap_size_m{0.0, 1.0};
  double platform_size_m = 3.0;
  template <class V>
  void Visit(V& v) {
    v("gap_size_m", gap_size_m);
    v("platform_size_m", platform_size_m, Check::NonNegative());
  }
};

struct PitParams {
  LinearInDifficulty depth_m{0.0, 1.0};
  double platform_size_m = 4.0;
  template <class V>
  void Visit(V& v) {
    v("depth_m", depth_m);
    v("platform_size_m", platform_size_m, Check::NonNegative());
  }
};

struct FamilyParams {
  SlopeParams slope;
  RoughSlopeParams rough_slope;
  BumpsParams bumps;
  StairsParams stairs;
  DiscreteObstaclesParams discrete_obstacles;
  SteppingStonesParams stepping_stones;
  GapParams gap;
  PitParams pit;
  template <class V>
  void Visit(V& v) {
    v("slope", slope);
    v("rough_slope", rough_slope);
    v("bumps", bumps);
    v("stairs", stairs);
    v("discrete_obstacles", discrete_obstacles);
    v("stepping_stones", stepping_stones);
    v("gap", gap);
    v("pit", pit);
  }
};

// Every family name a config may use.
const std::vector<std::string>& FamilyNames();

}  // namespace mtac::terrain
