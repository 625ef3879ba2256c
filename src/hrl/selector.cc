#include "hrl/selector.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace mtac::hrl {

int NumHighLevelActions(const ControllerConfig& config, int num_experts) {
  return num_experts + (config.d_max_s > config.d_min_s ? 1 : 0);
}

int DurationSteps(const ControllerConfig& config, float u, double dt_s) {
  double d_s = config.d_min_s;
  if (config.d_max_s > config.d_min_s)
    d_s += (config.d_max_s - config.d_min_s) / (1.0 + std::exp(-static_cast<double>(u)));
  return std::max(1, static_cast<int>(std::lround(d_s / dt_s)));
}

void DecodeDecision(const ControllerConfig& config, std::span<const float> action, int num_experts,
                    double dt_s, Decision& decision) {
  if (static_cast<int>(action.size()) != NumHighLevelActions(config, num_experts))
    throw Error("DecodeDecision: high-level action of size " + std::to_string(action.size()) +
                ", expected " + std::to_string(NumHighLevelActions(config, num_experts)));
  decision.confidences.resize(num_experts);
  decision.weights.resize(num_experts);
  int best = 0;
  for (int k = 0; k < num_experts; ++k) {
    decision.confidences[k] = action[k];
    if (action[k] > action[best]) best = k;
  }
  decision.expert = best;
  if (config.selector == "blend") {
    // Softmax, shifted by the maximum for range safety.
    double sum = 0.0;
    for (int k = 0; k < num_experts; ++k)
      sum += std::exp((action[k] - action[best]) / config.blend_temperature);
    for (int k = 0; k < num_experts; ++k)
      decision.weights[k] =
          static_cast<float>(std::exp((action[k] - action[best]) / config.blend_temperature) / sum);
  } else {
    std::fill(decision.weights.begin(), decision.weights.end(), 0.0f);
    decision.weights[best] = 1.0f;
  }
  const float u = num_experts < static_cast<int>(action.size()) ? action[num_experts] : 0.0f;
  decision.duration_steps = DurationSteps(config, u, dt_s);
}

void MixExpertActions(std::span<const float> weights, std::span<const float* const> expert_actions,
                      int action_size, float* out) {
  std::fill(out, out + action_size, 0.0f);
  for (size_t k = 0; k < weights.size(); ++k) {
    if (weights[k] == 0.0f) continue;
    const float w = weights[k];
    const float* a = expert_actions[k];
    if (w == 1.0f) {
      for (int j = 0; j < action_size; ++j) out[j] += a[j];
    } else {
      for (int j = 0; j < action_size; ++j) out[j] += w * a[j];
    }
  }
}

}  // namespace mtac::hrl
