#include "hrl/categorical_policy.h"

#include <algorithm>
#include <cmath>

#include "rl/gaussian.h"

namespace mtac::hrl {

void LogSoftmax(std::span<const float> logits, std::span<double> out) {
  const double top = *std::max_element(logits.begin(), logits.end());
  double sum = 0.0;
  for (float z : logits) sum += std::exp(z - top);
  const double log_sum = top + std::log(sum);
  for (size_t j = 0; j < logits.size(); ++j) out[j] = logits[j] - log_sum;
}

int SampleCategorical(std::span<const float> logits, Rng& rng) {
  double log_p[64];
  LogSoftmax(logits, std::span<double>(log_p, logits.size()));
  const double x = rng.Uniform01();
  double cumulative = 0.0;
  for (size_t j = 0; j + 1 < logits.size(); ++j) {
    cumulative += std::exp(log_p[j]);
    if (x < cumulative) return static_cast<int>(j);
  }
  return static_cast<int>(logits.size()) - 1;
}

double CategoricalLogProb(std::span<const float> action, std::span<const float> out,
                          std::span<const float> std, int num_experts) {
  double log_p[64];
  LogSoftmax(out.first(num_experts), std::span<double>(log_p, num_experts));
  const int k = static_cast<int>(std::max_element(action.begin(), action.begin() + num_experts) -
                                 action.begin());
  double result = log_p[k];
  if (static_cast<int>(action.size()) > num_experts)
    result += rl::GaussianLogProb(action.data() + num_experts, out.data() + num_experts,
                                  std.data() + num_experts, 1);
  return result;
}

double CategoricalKl(std::span<const float> out_old, std::span<const float> out,
                     std::span<const float> std_old, std::span<const float> std, int num_experts) {
  double log_p_old[64], log_p[64];
  LogSoftmax(out_old.first(num_experts), std::span<double>(log_p_old, num_experts));
  LogSoftmax(out.first(num_experts), std::span<double>(log_p, num_experts));
  double kl = 0.0;
  for (int j = 0; j < num_experts; ++j) kl += std::exp(log_p_old[j]) * (log_p_old[j] - log_p[j]);
  if (static_cast<int>(out.size()) > num_experts)
    kl += rl::GaussianKl(out_old.data() + num_experts, std_old.data() + num_experts,
                         out.data() + num_experts, std.data() + num_experts, 1);
  return kl;
}

double CategoricalEntropy(std::span<const float> logits) {
  double log_p[64];
  LogSoftmax(logits, std::span<double>(log_p, logits.size()));
  double h = 0.0;
  for (size_t j = 0; j < logits.size(); ++j) h -= std::exp(log_p[j]) * log_p[j];
  return h;
}

}  // namespace mtac::hrl
