#pragma once
// The high-level action and what it selects (Algorithm 1): one confidence per expert, then, when
// the duration is learned, one raw duration output u. `argmax` runs the expert of highest
// confidence (one-hot weights); `blend` mixes the experts' joint actions with
// softmax(confidence / blend_temperature) weights. The duration maps into [d_min_s, d_max_s]
// through a sigmoid and is rounded to whole control steps.

#include <span>
#include <vector>

#include "hrl/controller_config.h"

namespace mtac::hrl {

// What one high-level action decided for one robot.
struct Decision {
  int expert = -1;                 // the expert that runs (blend: the largest weight)
  std::vector<float> confidences;  // (num_experts) the policy's confidences
  std::vector<float> weights;      // (num_experts) one-hot (argmax) or softmax (blend)
  int duration_steps = 0;          // control steps the decision holds
};

// Size of the high-level action: num_experts, plus one when d_max_s > d_min_s.
int NumHighLevelActions(const ControllerConfig& config, int num_experts);

// Control steps for the raw duration output u (ignored when d_min_s == d_max_s):
// max(1, round((d_min_s + (d_max_s - d_min_s) sigmoid(u)) / dt_s)).
int DurationSteps(const ControllerConfig& config, float u, double dt_s);

// Decodes `action` (NumHighLevelActions values) into `decision`, whose vectors are resized to
// num_experts (no allocation once sized). Ties in argmax go to the lowest index.
void DecodeDecision(const ControllerConfig& config, std::span<const float> action, int num_experts,
                    double dt_s, Decision& decision);

// out (action_size) = sum_k weights[k] * expert_actions[k] (action_size each); experts with
// weight 0 are skipped, so a one-hot weight returns that expert's action exactly.
void MixExpertActions(std::span<const float> weights, std::span<const float* const> expert_actions,
                      int action_size, float* out);

}  // namespace mtac::hrl
