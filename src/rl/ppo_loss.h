#pragma once
// The per-sample terms of rsl_rl's PPO loss and its adaptive learning-rate rule. Each term returns
// its value and derivative; at the kinks the derivative follows PyTorch's autograd (torch.max
// splits the gradient evenly on ties, torch.clamp passes it where the input lies inside the
// closed interval).

namespace mtac::rl {

struct LossTerm {
  double loss = 0.0;
  double derivative = 0.0;  // d loss / d (the argument named in the function)
};

// max(-A rho, -A clip(rho, 1 - clip, 1 + clip)); derivative with respect to the ratio rho.
LossTerm ClippedSurrogate(double ratio, double advantage, double clip);

// Clipped: max((V - R)^2, (V_old + clip(V - V_old, -clip, clip) - R)^2); unclipped: (V - R)^2.
// Derivative with respect to V.
LossTerm ValueLoss(double value, double value_old, double ret, double clip, bool use_clipped);

// rsl_rl's adaptive schedule, applied per minibatch from its mean KL:
//   KL > 2 desired_kl         -> lr = max(1e-5, lr / 1.5)
//   0 < KL < desired_kl / 2   -> lr = min(1e-2, lr * 1.5)
inline constexpr double kMinLearningRate = 1e-5;
inline constexpr double kMaxLearningRate = 1e-2;
double AdaptLearningRate(double learning_rate, double kl, double desired_kl);

}  // namespace mtac::rl
