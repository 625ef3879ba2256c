#pragma once
// One trained low-level policy (an expert or the generalist, schema "mtac.policy") behind the
// PolicyDriver interface: its actor mean for every active robot.

#include <vector>

#include "policy/policy_driver.h"
#include "policy/policy_file.h"
#include "policy/policy_inference.h"

namespace mtac::policy {

class SinglePolicyDriver final : public PolicyDriver {
 public:
  SinglePolicyDriver(LoadedPolicy policy, int num_robots);
  const TrainExpertConfig& low_level_config() const override { return policy_.config; }
  void ResetEpisode(int) override {}
  void Act(const env::LocomotionEnv& env, std::span<const float> observations,
           std::span<float> actions) override;

 private:
  LoadedPolicy policy_;
  int num_robots_;
  PolicyInference inference_;
  std::vector<float> gathered_observations_, gathered_actions_;  // scratch, sized on first use
};

}  // namespace mtac::policy
