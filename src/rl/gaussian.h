#pragma once
// A diagonal Gaussian over actions, N(mean, diag(std^2)), with std a free positive vector
// (rsl_rl parameterises the standard deviation itself, not its logarithm, and does not clamp
// it). All quantities are summed over the action dimensions, as rsl_rl does:
//   log p(a) = sum_j [ -(a_j - mean_j)^2 / (2 std_j^2) - ln std_j - ln(2 pi) / 2 ]
//   H        = sum_j [ 1/2 + ln(2 pi) / 2 + ln std_j ]
//   KL(old || new) = sum_j [ ln(std_j / std_old_j + 1e-5)
//                           + (std_old_j^2 + (mean_old_j - mean_j)^2) / (2 std_j^2) - 1/2 ]
// (the KL is rsl_rl's expression, with its 1e-5 inside the logarithm).

#include <vector>

namespace mtac::rl {

// Log-density of `action` under N(mean, std^2); each array has `size` entries.
double GaussianLogProb(const float* action, const float* mean, const float* std, int size);

// Adds the gradient of the log-density, scaled by `scale`, to d_mean and d_std:
//   d/d mean_j = (a_j - mean_j) / std_j^2,   d/d std_j = (a_j - mean_j)^2 / std_j^3 - 1 / std_j.
void AddGaussianLogProbGradient(const float* action, const float* mean, const float* std, int size,
                                double scale, float* d_mean, double* d_std);

// Entropy of N(., std^2), summed over the `size` dimensions.
double GaussianEntropy(const float* std, int size);

// rsl_rl's KL divergence from the rollout Gaussian (mean_old, std_old) to (mean, std).
double GaussianKl(const float* mean_old, const float* std_old, const float* mean, const float* std,
                  int size);

// The same quantities for many samples sharing one std (and one rollout std_old), with the
// per-dimension constants (ln std, 1 / std^2, the std-only part of the KL) computed once by Set().
class GaussianBatchTerms {
 public:
  explicit GaussianBatchTerms(int size) : size_(size), inv_var_(size), inv_std_(size) {}
  // Recomputes the constants for the current std and the rollout's std_old (no allocation).
  void Set(const float* std, const float* std_old);

  double LogProb(const float* action, const float* mean) const;
  // As AddGaussianLogProbGradient.
  void AddLogProbGradient(const float* action, const float* mean, double scale, float* d_mean,
                          double* d_std) const;
  double Kl(const float* mean_old, const float* mean) const;

 private:
  int size_ = 0;
  std::vector<double> inv_var_;  // 1 / std_j^2
  std::vector<double> inv_std_;  // 1 / std_j
  double log_normaliser_ = 0.0;  // sum_j (ln std_j + ln(2 pi) / 2)
  double kl_constant_ =
      0.0;  // sum_j [ln(std_j / std_old_j + 1e-5) + std_old_j^2 / (2 std_j^2) - 1/2]
};

}  // namespace mtac::rl
