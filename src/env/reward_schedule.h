#pragma once
// A reward-scale curriculum: scales that change with the training iteration, as Isaac Lab's
// modify_reward_weight curriculum term does. Each ramp moves one term's scale linearly from the
// config's value (rewards.scales.TERM) at start_iteration to `scale` at end_iteration and holds it
// afterwards; start_iteration == end_iteration is a step change. Iterations are numbered as in the
// training log (the first is 1). Ramps apply in list order, so a later ramp of the same term
// starts from where the earlier one left it.

#include <limits>
#include <string>
#include <vector>

#include "core/config.h"
#include "env/reward_config.h"

namespace mtac::env {

struct RewardScaleRamp {
  std::string term;  // a reward term name, e.g. feet_air_time
  double scale = std::numeric_limits<double>::quiet_NaN();  // required: reached at end_iteration
  int start_iteration = 1;                                  // the scale before it is unchanged
  int end_iteration = 1;
  template <class V>
  void Visit(V& v) {
    v("term", term);
    v("scale", scale);
    v("start_iteration", start_iteration, config::Check::Positive());
    v("end_iteration", end_iteration, config::Check::Positive());
  }
};

// "" or what is wrong, naming the key `key`[i].
std::string ValidateRewardSchedule(const std::vector<RewardScaleRamp>& ramps,
                                   const std::string& key);

// The scales in force during `iteration` (1-based); throws mtac::Error for a term that is not a
// reward term (a schedule built in code without ValidateRewardSchedule).
RewardScales ScheduledRewardScales(const RewardScales& base,
                                   const std::vector<RewardScaleRamp>& ramps, long iteration);

}  // namespace mtac::env
