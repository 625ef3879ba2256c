#include "policy/policy_inference.h"

#include <algorithm>

namespace mtac::policy {

PolicyInference::PolicyInference(const rl::ActorCritic& model, int max_rows)
    : model_(model), workspace_(model.actor().shape(), max_rows) {}

void PolicyInference::Act(const float* observations, int rows, float* actions) {
  const int obs_size = model_.shape().observation_size;
  const int act_size = model_.action_size();
  // One row at a time: Eigen takes another code path (GEMV) for a single row than for a block
  // (blocked GEMM, with its own treatment of leftover rows), so a batched product would make a
  // robot's action depend, in its last bits, on how many robots share the batch and where it sits
  // in it; evaluation trials would then change with the sweep's size.
  for (int first = 0; first < rows; ++first) {
    const int n = 1;
    model_.actor().Forward(
        model_.params(),
        rl::ConstMatrixMap(observations + static_cast<size_t>(first) * obs_size, n, obs_size),
        workspace_);
    const rl::ConstMatrixMap out = workspace_.output();
    for (int r = 0; r < n; ++r)
      for (int k = 0; k < act_size; ++k)
        actions[static_cast<size_t>(first + r) * act_size + k] = out(r, k);
  }
}

}  // namespace mtac::policy
