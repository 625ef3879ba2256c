#include "rl/adam.h"

#include <cmath>

namespace mtac::rl {

double ClipGradientNorm(float* grads, size_t size, double max_norm) {
  double sum_sq = 0.0;
  for (size_t i = 0; i < size; ++i) sum_sq += static_cast<double>(grads[i]) * grads[i];
  const double norm = std::sqrt(sum_sq);
  const double coef = max_norm / (norm + 1e-6);
  if (coef < 1.0) {
    const float scale = static_cast<float>(coef);
    for (size_t i = 0; i < size; ++i) grads[i] *= scale;
  }
  return norm;
}

Adam::Adam(size_t size) : exp_avg_(size, 0.0f), exp_avg_sq_(size, 0.0f) {}

void Adam::Step(float* params, const float* grads, double lr) {
  ++step_;
  const float beta1 = static_cast<float>(kBeta1);
  const float beta2 = static_cast<float>(kBeta2);
  const double bias_correction1 = 1.0 - std::pow(kBeta1, static_cast<double>(step_));
  const double bias_correction2 = 1.0 - std::pow(kBeta2, static_cast<double>(step_));
  const float step_size = static_cast<float>(lr / bias_correction1);
  const float inv_sqrt_bc2 = static_cast<float>(1.0 / std::sqrt(bias_correction2));
  const float eps = static_cast<float>(kEpsilon);
  float* m = exp_avg_.data();
  float* v = exp_avg_sq_.data();
  const size_t n = exp_avg_.size();
  for (size_t i = 0; i < n; ++i) {
    const float g = grads[i];
    m[i] = beta1 * m[i] + (1.0f - beta1) * g;
    v[i] = beta2 * v[i] + (1.0f - beta2) * g * g;
    params[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_sqrt_bc2 + eps);
  }
}

}  // namespace mtac::rl
