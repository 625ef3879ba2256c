#pragma once
// Settings of the MTAC high-level controller (docs/high_level.md): how its action chooses the
// expert (selector), how long a choice holds (duration bounds) and what it observes. YAML keys
// equal the field names (section `controller` of configs/high_level.yaml).

#include <string>

#include "core/config.h"

namespace mtac::hrl {

struct ControllerConfig {
  // "argmax": one continuous confidence per expert, the highest runs (the paper);
  // "blend": softmax(confidence / blend_temperature) weights mix the experts' actions at every
  // control step while the decision holds (the paper's future work; d_min_s = d_max_s = dt gives
  // a gate re-evaluated every step);
  // "categorical": a discrete choice drawn from a learned categorical distribution over the
  // experts (softmax of the first outputs; hrl/categorical_policy.h); deterministic use runs its
  // mode.
  std::string selector = "argmax";
  // "paper": v_GB_B, w_GB_B, g_B, command, joint positions, joint velocities (36 values, taken
  // from the experts' own scaled observation); "compact_15": v_GB_B, w_GB_B, g_B, command and a
  // one-hot of the previously active expert (15 values with three experts; the paper's "R^15");
  // "paper_history": "paper" plus the joint positions and velocities of earlier control steps,
  // every history.interval_s over the last history.duration_s (5 x 24 more values by default), so
  // that the decision sees how the legs moved, not only where they are.
  std::string observation = "paper";
  struct History {            // "paper_history" only
    double duration_s = 0.5;  // how far back
    double interval_s = 0.1;  // between two rows
    template <class V>
    void Visit(V& v) {
      v("duration_s", duration_s, config::Check::Positive());
      v("interval_s", interval_s, config::Check::Positive());
    }
    bool operator==(const History&) const = default;
  } history;
  // Ablation: add terrain height samples around the base (a grid of height_grid_x x
  // height_grid_y points, height_spacing_m apart, starting at the base and extending forward in
  // the heading frame), clip(z_base - 0.5 - h, -1, 1) * 5 as legged_gym's height measurements.
  bool height_samples = false;
  int height_grid_x = 5;
  int height_grid_y = 3;
  double height_spacing_m = 0.3;
  // Duration of a decision: the policy's last output u maps to
  // d = d_min_s + (d_max_s - d_min_s) * sigmoid(u), rounded to whole control steps (>= 1). With
  // d_min_s == d_max_s the policy has no duration output.
  double d_min_s = 0.2;
  double d_max_s = 1.0;
  double blend_temperature = 1.0;

  template <class V>
  void Visit(V& v) {
    using config::Check;
    v("selector", selector, Check::OneOf({"argmax", "blend", "categorical"}));
    v("observation", observation, Check::OneOf({"paper", "compact_15", "paper_history"}));
    // Added 2026-12-17; written out only when changed, so older controllers stay up to date.
    v("history", history, Check::OmittedAtDefault());
    v("height_samples", height_samples);
    v("height_grid_x", height_grid_x, Check::Range(1, 64));
    v("height_grid_y", height_grid_y, Check::Range(1, 64));
    v("height_spacing_m", height_spacing_m, Check::Positive());
    v("d_min_s", d_min_s, Check::Positive());
    v("d_max_s", d_max_s, Check::Positive());
    v("blend_temperature", blend_temperature, Check::Positive());
  }
  // Empty when consistent, else the problem (key and reason).
  std::string Validate() const {
    if (d_max_s < d_min_s) return "controller.d_max_s: must be >= controller.d_min_s";
    if (history.duration_s < history.interval_s)
      return "controller.history.duration_s: expected at least controller.history.interval_s";
    return "";
  }
};

}  // namespace mtac::hrl
