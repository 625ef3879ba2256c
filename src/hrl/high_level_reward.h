#pragma once
// The high-level reward of one control step (docs/high_level.md), summed over a decision with
// discount gamma^j by the trainer:
//   r = progress_per_m * (x_t - x_{t-1})                       progress toward the goal line (m)
//     + tracking_per_s * exp(-|v_cmd_xy - v_xy|^2 / tracking_sigma) * dt_s
//     - fall * [fell]  + success * [crossed the goal line]
//     - time_per_s * dt_s

#include "core/config.h"

namespace mtac::hrl {

struct HighLevelRewardConfig {
  double progress_per_m = 1.0;
  double tracking_per_s = 0.5;
  double tracking_sigma = 0.25;  // (m/s)^2, as legged_gym's tracking_sigma
  double fall = 5.0;
  double success = 5.0;
  double time_per_s = 0.0;
  template <class V>
  void Visit(V& v) {
    using config::Check;
    v("progress_per_m", progress_per_m, Check::NonNegative());
    v("tracking_per_s", tracking_per_s, Check::NonNegative());
    v("tracking_sigma", tracking_sigma, Check::Positive());
    v("fall", fall, Check::NonNegative());
    v("success", success, Check::NonNegative());
    v("time_per_s", time_per_s, Check::NonNegative());
  }
};

struct HighLevelStepInputs {
  double progress_m = 0.0;        // x_t - x_{t-1} along the course (+x)
  double lin_vel_error_sq = 0.0;  // |v_cmd_xy - v_xy|^2 in the base frame, (m/s)^2
  bool fell = false;
  bool reached_goal = false;
  double dt_s = 0.02;
};

double HighLevelStepReward(const HighLevelRewardConfig& config, const HighLevelStepInputs& in);

}  // namespace mtac::hrl
