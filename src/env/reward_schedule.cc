#include "env/reward_schedule.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/error.h"
#include "env/rewards.h"

namespace mtac::env {

namespace {

// The scale of the term named `name` in `scales`, or nullptr.
double* FindScale(RewardScales& scales, std::string_view name) {
  double* found = nullptr;
  auto visitor = [&](std::string_view key, double& value) {
    if (key == name) found = &value;
  };
  scales.Visit(visitor);
  return found;
}

}  // namespace

std::string ValidateRewardSchedule(const std::vector<RewardScaleRamp>& ramps,
                                   const std::string& key) {
  RewardScales probe;
  for (size_t i = 0; i < ramps.size(); ++i) {
    const std::string at = key + "[" + std::to_string(i) + "]";
    if (!FindScale(probe, ramps[i].term)) {
      std::string names;
      for (int t = 0; t < kNumRewardTerms; ++t)
        names += (t ? ", " : "") + std::string(RewardTermName(t));
      return at + ".term: '" + ramps[i].term + "' is not a reward term (expected one of " + names +
             ")";
    }
    if (!std::isfinite(ramps[i].scale))
      return at + ".scale: expected the term's scale at end_iteration (a finite number)";
    if (ramps[i].end_iteration < ramps[i].start_iteration)
      return at + ".end_iteration: expected at least start_iteration (" +
             std::to_string(ramps[i].start_iteration) + "), got " +
             std::to_string(ramps[i].end_iteration);
  }
  return "";
}

RewardScales ScheduledRewardScales(const RewardScales& base,
                                   const std::vector<RewardScaleRamp>& ramps, long iteration) {
  RewardScales scales = base;
  for (const RewardScaleRamp& ramp : ramps) {
    double* value = FindScale(scales, ramp.term);
    if (!value) throw Error("reward_schedule: '" + ramp.term + "' is not a reward term");
    if (iteration < ramp.start_iteration) continue;
    const long span = ramp.end_iteration - ramp.start_iteration;
    const double fraction =
        span == 0 ? 1.0
                  : std::min(1.0, static_cast<double>(iteration - ramp.start_iteration) /
                                      static_cast<double>(span));
    *value += fraction * (ramp.scale - *value);
  }
  return scales;
}

}  // namespace mtac::env
