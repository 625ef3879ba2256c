#pragma once
// Deterministic inference of a trained policy: the actor mean for a batch of observations,
// computed row by row so that each row's result is bit-identical whatever the batch size and the
// row's position in it; buffers allocated once.

#include "rl/actor_critic.h"
#include "rl/mlp.h"

namespace mtac::policy {

class PolicyInference {
 public:
  PolicyInference(const rl::ActorCritic& model, int max_rows);
  // actions (rows x action_size) <- actor mean of observations (rows x observation_size).
  void Act(const float* observations, int rows, float* actions);

 private:
  const rl::ActorCritic& model_;
  rl::MlpWorkspace workspace_;
};

}  // namespace mtac::policy
