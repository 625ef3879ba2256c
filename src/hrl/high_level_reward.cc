#include "hrl/high_level_reward.h"

#include <cmath>

namespace mtac::hrl {

double HighLevelStepReward(const HighLevelRewardConfig& c, const HighLevelStepInputs& in) {
  double r = c.progress_per_m * in.progress_m;
  r += c.tracking_per_s * std::exp(-in.lin_vel_error_sq / c.tracking_sigma) * in.dt_s;
  if (in.fell) r -= c.fall;
  if (in.reached_goal) r += c.success;
  r -= c.time_per_s * in.dt_s;
  return r;
}

}  // namespace mtac::hrl
