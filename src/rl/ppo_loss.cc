#include "rl/ppo_loss.h"

#include <algorithm>

namespace mtac::rl {

namespace {

// d max(a, b) split between a and b: weights (1, 0), (0, 1) or (1/2, 1/2).
void MaxWeights(double a, double b, double& weight_a, double& weight_b) {
  weight_a = a > b ? 1.0 : (a < b ? 0.0 : 0.5);
  weight_b = 1.0 - weight_a;
}

}  // namespace

LossTerm ClippedSurrogate(double ratio, double advantage, double clip) {
  const double lo = 1.0 - clip;
  const double hi = 1.0 + clip;
  const double clipped = std::clamp(ratio, lo, hi);
  const double unclipped_loss = -advantage * ratio;
  const double clipped_loss = -advantage * clipped;
  double w_unclipped = 0.0, w_clipped = 0.0;
  MaxWeights(unclipped_loss, clipped_loss, w_unclipped, w_clipped);
  const double clamp_slope = (ratio >= lo && ratio <= hi) ? 1.0 : 0.0;
  return {std::max(unclipped_loss, clipped_loss),
          -advantage * (w_unclipped + w_clipped * clamp_slope)};
}

LossTerm ValueLoss(double value, double value_old, double ret, double clip, bool use_clipped) {
  const double error = value - ret;
  if (!use_clipped) return {error * error, 2.0 * error};
  const double change = value - value_old;
  const double clipped_error = value_old + std::clamp(change, -clip, clip) - ret;
  const double loss = error * error;
  const double clipped_loss = clipped_error * clipped_error;
  double w, w_clipped;
  MaxWeights(loss, clipped_loss, w, w_clipped);
  const double clamp_slope = (change >= -clip && change <= clip) ? 1.0 : 0.0;
  return {std::max(loss, clipped_loss),
          w * 2.0 * error + w_clipped * 2.0 * clipped_error * clamp_slope};
}

double AdaptLearningRate(double learning_rate, double kl, double desired_kl) {
  if (kl > desired_kl * 2.0) return std::max(kMinLearningRate, learning_rate / 1.5);
  if (kl < desired_kl / 2.0 && kl > 0.0) return std::min(kMaxLearningRate, learning_rate * 1.5);
  return learning_rate;
}

}  // namespace mtac::rl
