#pragma once
// The `categorical` selector's policy (docs/high_level.md): the high-level actor's first
// num_experts outputs are logits z of a categorical distribution over the experts; when the
// duration is learned, output num_experts is the mean mu of a Gaussian over the raw duration u,
// with the actor-critic's state-independent std s for that output (the std entries of the expert
// outputs are unused). A sampled action is stored as [one-hot(k), u], so argmax decoding runs
// expert k; the deterministic action (the actor output itself) runs the mode argmax z.
//   log pi(k, u) = log softmax(z)_k + log N(u; mu, s^2)
//   H            = -sum_j p_j log p_j + 1/2 + ln(2 pi)/2 + ln s
//   KL(old||new) = sum_j p_old_j (log p_old_j - log p_j) + Gaussian KL (rl/gaussian.h)

#include <span>

#include "core/rng.h"

namespace mtac::hrl {

// log softmax(logits) into out (n values), computed stably.
void LogSoftmax(std::span<const float> logits, std::span<double> out);

// Draws an expert from softmax(logits) with one uniform number.
int SampleCategorical(std::span<const float> logits, Rng& rng);

// log pi of a stored action [one-hot(k), u] under actor output `out` and std `std` (both
// action-sized; num_experts + duration entries).
double CategoricalLogProb(std::span<const float> action, std::span<const float> out,
                          std::span<const float> std, int num_experts);

// KL(old || new) of the whole policy (categorical plus the duration Gaussian when present).
double CategoricalKl(std::span<const float> out_old, std::span<const float> out,
                     std::span<const float> std_old, std::span<const float> std, int num_experts);

// Entropy of the categorical part only.
double CategoricalEntropy(std::span<const float> logits);

}  // namespace mtac::hrl
