#pragma once
// A diagonal Gaussian over actions, N(mean, diag(std^2)), with std a free positive vector
// (rsl_rl parameterises the standard deviation itself, not its logarithm, and does not clamp
// it). All quantities are summed over the action dimensions, as rsl_rl does:
//   log p(a) = sum_j [ -(a_j - mean_j)^2 / (2 std_j^2) - ln std_j - ln(2 pi) / 2 ]
//   H        = sum_j [ 1/2 + ln(2 pi) / 2 + ln std_j ]
//   KL(old || new) = sum_j [ ln(std_j / std_old_j + 1e-5)
//                           + (std_old_j^2 + (mean_old_j - mean_j)^2) / (2 std_j^2) - 1/2 ]
// (the KL is rsl_rl's expression, with its 1e-5 inside the logarithm).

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

}  // namespace mtac::rl
