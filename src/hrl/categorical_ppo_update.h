#pragma once
// rsl_rl's PPO update (clipped surrogate, clipped value loss, entropy bonus, adaptive learning
// rate, gradient-norm clip, Adam) for the `categorical` selector's policy
// (hrl/categorical_policy.h), run on the model, optimiser, rollout storage and minibatch stream
// of an rl::Ppo, so checkpoints and resume are those of the Gaussian learner. Single-threaded,
// hence independent of the thread count.

#include <cstdint>
#include <vector>

#include "rl/matrix.h"
#include "rl/mlp.h"
#include "rl/ppo.h"

namespace mtac::hrl {

class CategoricalPpoUpdate {
 public:
  CategoricalPpoUpdate(const rl::Ppo& ppo, int num_experts);
  // num_learning_epochs x num_mini_batches gradient steps over ppo's stored rollout (returns and
  // normalised advantages already computed), by rl::Ppo's update loop with this gradient.
  rl::UpdateStats Update(rl::Ppo& ppo);

  // Loss terms of the samples rows[0, count) as one minibatch; gradient() holds d loss / d params
  // (the test compares it with finite differences).
  rl::MinibatchLoss ComputeGradient(const rl::Ppo& ppo, const int64_t* rows, int count);
  const float* gradient() const { return gradient_.data(); }

 private:
  int num_experts_;
  rl::MlpWorkspace actor_ws_, critic_ws_;
  rl::AlignedFloats observations_, d_out_, d_value_, gradient_;
};

}  // namespace mtac::hrl
