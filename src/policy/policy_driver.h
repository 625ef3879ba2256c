#pragma once
// What `evaluate` and `play` drive a robot batch with: one trained low-level policy (an expert or
// the generalist, schema "mtac.policy"), or the MTAC controller that switches between frozen
// experts (schema "mtac.high_policy"). The environment is built from low_level_config(), so the
// observations handed to Act() are those the low-level policies were trained with.
//
//   auto driver = hrl::LoadPolicyDriver(path, num_robots);  // hrl/load_policy_driver.h
//   env::LocomotionEnv env(EvaluationEnvConfig(driver->low_level_config().env, ...), ...);
//   driver->ResetEpisode(i) for every robot, then per control step:
//   driver->Act(env, observations, actions); env.Step(actions, ...);

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "env/locomotion_env.h"
#include "policy/train_expert_config.h"

namespace mtac::policy {

class PolicyDriver {
 public:
  virtual ~PolicyDriver() = default;
  // The config (sim and env: robot, observation layout, control rate) the driven environment is
  // built from.
  virtual const TrainExpertConfig& low_level_config() const = 0;
  // Robot `robot` starts a new episode (the MTAC controller re-decides at its next Act).
  virtual void ResetEpisode(int robot) = 0;
  // Joint actions (num_robots x action_size) for the environment's current observations
  // (num_robots x observation_size); deterministic (the policies' means). Rows of robots that
  // `env` has made inactive are neither computed nor written.
  virtual void Act(const env::LocomotionEnv& env, std::span<const float> observations,
                   std::span<float> actions) = 0;
  // Names of the experts a controller switches between; empty for a single policy.
  virtual std::vector<std::string> expert_names() const { return {}; }
  // Index into expert_names() of the expert that produced robot's last action (for `blend`, the
  // one with the largest weight); -1 for a single policy.
  virtual int active_expert(int /*robot*/) const { return -1; }
  // The high-level outputs of robot's current decision, one per expert (argmax: confidences;
  // blend: the same, before the softmax), and the weights the experts' actions are mixed with
  // (argmax: one-hot); empty for a single policy.
  virtual std::span<const float> expert_confidences(int /*robot*/) const { return {}; }
  virtual std::span<const float> expert_weights(int /*robot*/) const { return {}; }
  // Control steps left before robot's next high-level decision (0: it decides at the next Act);
  // -1 for a single policy.
  virtual int remaining_decision_steps(int /*robot*/) const { return -1; }
};

}  // namespace mtac::policy
