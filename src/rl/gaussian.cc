#include "rl/gaussian.h"

#include <cmath>
#include <numbers>

namespace mtac::rl {

namespace {
const double kHalfLogTwoPi = 0.5 * std::log(2.0 * std::numbers::pi);
}

double GaussianLogProb(const float* action, const float* mean, const float* std, int size) {
  double sum = 0.0;
  for (int j = 0; j < size; ++j) {
    const double diff = static_cast<double>(action[j]) - mean[j];
    const double s = std[j];
    sum += -diff * diff / (2.0 * s * s) - std::log(s) - kHalfLogTwoPi;
  }
  return sum;
}

void AddGaussianLogProbGradient(const float* action, const float* mean, const float* std, int size,
                                double scale, float* d_mean, double* d_std) {
  for (int j = 0; j < size; ++j) {
    const double diff = static_cast<double>(action[j]) - mean[j];
    const double s = std[j];
    d_mean[j] += static_cast<float>(scale * diff / (s * s));
    d_std[j] += scale * (diff * diff / (s * s * s) - 1.0 / s);
  }
}

double GaussianEntropy(const float* std, int size) {
  double sum = 0.0;
  for (int j = 0; j < size; ++j) sum += 0.5 + kHalfLogTwoPi + std::log(static_cast<double>(std[j]));
  return sum;
}

double GaussianKl(const float* mean_old, const float* std_old, const float* mean, const float* std,
                  int size) {
  double sum = 0.0;
  for (int j = 0; j < size; ++j) {
    const double s = std[j];
    const double s_old = std_old[j];
    const double diff = static_cast<double>(mean_old[j]) - mean[j];
    sum += std::log(s / s_old + 1e-5) + (s_old * s_old + diff * diff) / (2.0 * s * s) - 0.5;
  }
  return sum;
}

}  // namespace mtac::rl
