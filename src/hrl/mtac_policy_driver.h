#pragma once
// The MTAC controller behind the policy::PolicyDriver interface (evaluate, play): the trained
// high-level policy's mean action decides, the frozen experts act.

#include <memory>

#include "hrl/high_policy_file.h"
#include "hrl/mtac_controller.h"
#include "policy/policy_driver.h"

namespace mtac::hrl {

class MtacPolicyDriver final : public policy::PolicyDriver {
 public:
  MtacPolicyDriver(LoadedHighPolicy policy, int num_robots);

  const policy::TrainExpertConfig& low_level_config() const override {
    return policy_.experts->low_level_config();
  }
  void ResetEpisode(int robot) override { controller_.ResetRobot(robot); }
  void Act(const env::LocomotionEnv& env, std::span<const float> observations,
           std::span<float> actions) override;
  std::vector<std::string> expert_names() const override { return policy_.experts->names; }
  int active_expert(int robot) const override { return controller_.decision(robot).expert; }
  std::span<const float> expert_confidences(int robot) const override {
    return controller_.decision(robot).confidences;
  }
  std::span<const float> expert_weights(int robot) const override {
    return controller_.decision(robot).weights;
  }
  int remaining_decision_steps(int robot) const override {
    return controller_.clock(robot).remaining_steps();
  }

  const MtacController& controller() const { return controller_; }

 private:
  LoadedHighPolicy policy_;
  MtacController controller_;
  policy::PolicyInference inference_;
  std::vector<float> batch_observations_;  // (num_robots x high observation size), due rows
  std::vector<float> batch_actions_;       // (num_robots x high action size)
};

}  // namespace mtac::hrl
