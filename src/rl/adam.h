#pragma once
// Adam with PyTorch's defaults (beta1 0.9, beta2 0.999, eps 1e-8, no weight decay, no amsgrad),
// following torch.optim.Adam's single-tensor update:
//   m <- beta1 m + (1 - beta1) g;  v <- beta2 v + (1 - beta2) g^2;  t <- t + 1
//   p <- p - lr / (1 - beta1^t) * m / (sqrt(v) / sqrt(1 - beta2^t) + eps)
// and global gradient-norm clipping as torch.nn.utils.clip_grad_norm_:
//   g <- g * min(1, max_norm / (||g||_2 + 1e-6)).

#include <cstddef>
#include <cstdint>

#include "rl/matrix.h"

namespace mtac::rl {

// Scales grads[0, size) so that their L2 norm is at most max_norm; returns the norm before.
double ClipGradientNorm(float* grads, size_t size, double max_norm);

class Adam {
 public:
  static constexpr double kBeta1 = 0.9;
  static constexpr double kBeta2 = 0.999;
  static constexpr double kEpsilon = 1e-8;

  explicit Adam(size_t size);

  // One step on params[0, size) with gradient grads and learning rate lr.
  void Step(float* params, const float* grads, double lr);

  size_t size() const { return exp_avg_.size(); }
  int64_t step() const { return step_; }
  // First and second moment estimates, same layout as the parameters.
  float* exp_avg() { return exp_avg_.data(); }
  const float* exp_avg() const { return exp_avg_.data(); }
  float* exp_avg_sq() { return exp_avg_sq_.data(); }
  const float* exp_avg_sq() const { return exp_avg_sq_.data(); }
  void set_step(int64_t step) { step_ = step; }

 private:
  AlignedFloats exp_avg_;
  AlignedFloats exp_avg_sq_;
  int64_t step_ = 0;
};

}  // namespace mtac::rl
