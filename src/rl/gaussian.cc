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

void GaussianBatchTerms::Set(const float* std, const float* std_old) {
  log_normaliser_ = 0.0;
  kl_constant_ = 0.0;
  for (int j = 0; j < size_; ++j) {
    const double s = std[j];
    const double s_old = std_old[j];
    inv_std_[j] = 1.0 / s;
    inv_var_[j] = 1.0 / (s * s);
    log_normaliser_ += std::log(s) + kHalfLogTwoPi;
    kl_constant_ += std::log(s / s_old + 1e-5) + s_old * s_old / (2.0 * s * s) - 0.5;
  }
}

double GaussianBatchTerms::LogProb(const float* action, const float* mean) const {
  double sum_sq = 0.0;
  for (int j = 0; j < size_; ++j) {
    const double diff = static_cast<double>(action[j]) - mean[j];
    sum_sq += diff * diff * inv_var_[j];
  }
  return -0.5 * sum_sq - log_normaliser_;
}

void GaussianBatchTerms::AddLogProbGradient(const float* action, const float* mean, double scale,
                                            float* d_mean, double* d_std) const {
  for (int j = 0; j < size_; ++j) {
    const double diff = static_cast<double>(action[j]) - mean[j];
    d_mean[j] += static_cast<float>(scale * diff * inv_var_[j]);
    d_std[j] += scale * (diff * diff * inv_var_[j] - 1.0) * inv_std_[j];
  }
}

double GaussianBatchTerms::Kl(const float* mean_old, const float* mean) const {
  double sum_sq = 0.0;
  for (int j = 0; j < size_; ++j) {
    const double diff = static_cast<double>(mean_old[j]) - mean[j];
    sum_sq += diff * diff * inv_var_[j];
  }
  return kl_constant_ + 0.5 * sum_sq;
}

}  // namespace mtac::rl
