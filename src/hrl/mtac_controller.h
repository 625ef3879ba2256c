#pragma once
// The MTAC controller of Algorithm 1 for a batch of robots: at each robot's decision the
// high-level action (one confidence per expert and a duration) chooses which frozen expert drives
// its legs (argmax) or how the experts' actions are mixed (blend) for the next d control steps;
// then it decides again. Where the high-level action comes from is the caller's: the trained
// policy's mean (MtacPolicyDriver) or a sample during training (train-high).
//
// Per control step:
//   const auto& due = controller.FindDueRobots(env, observations);  // builds their o^high
//   for (int i : due) controller.Decide(i, high_action_of(controller.high_observation(i)));
//   controller.ComputeActions(observations, actions);               // runs the experts

#include <memory>
#include <span>
#include <vector>

#include "env/locomotion_env.h"
#include "hrl/controller_config.h"
#include "hrl/decision_clock.h"
#include "hrl/expert_set.h"
#include "hrl/high_level_observation.h"
#include "hrl/selector.h"
#include "policy/policy_inference.h"

namespace mtac::hrl {

class MtacController {
 public:
  // `dt_s` is the control period of the environment (the experts' policy step).
  MtacController(std::shared_ptr<const ExpertSet> experts, const hrl::ControllerConfig& config,
                 int num_robots, double dt_s);

  int num_robots() const { return num_robots_; }
  int num_experts() const { return experts_->size(); }
  const ExpertSet& experts() const { return *experts_; }
  const hrl::ControllerConfig& config() const { return config_; }
  int high_observation_size() const { return observation_.size(); }
  int high_action_size() const { return hrl::NumHighLevelActions(config_, num_experts()); }

  // Robot `i` starts an episode: it decides at the next step and has no previous expert.
  void ResetRobot(int i);
  // Robot `i` decides at the next step; its previous expert is kept.
  void ForceDecision(int i) { clocks_[i].Reset(); }

  // The active robots whose decision is due before this control step, in increasing order; their
  // high-level observations are written (high_observation(i)). `observations` are the env's
  // (num_robots x experts' observation size).
  const std::vector<int>& FindDueRobots(const env::LocomotionEnv& env,
                                        std::span<const float> observations);
  // Writes robot i's high-level observation at the current state into `out`
  // (high_observation_size()), as FindDueRobots does for due robots.
  void BuildHighObservation(const env::LocomotionEnv& env, std::span<const float> observations,
                            int i, std::span<float> out) const;
  std::span<const float> high_observation(int i) const {
    return std::span<const float>(high_observations_)
        .subspan(static_cast<size_t>(i) * observation_.size(), observation_.size());
  }
  // Applies a high-level action (high_action_size() values) to robot `i`.
  void Decide(int i, std::span<const float> high_action);

  // Joint actions (num_robots x action_size) of every active robot of `env` from the experts,
  // then one control step on its decision clock; inactive robots (evaluation: trial decided) are
  // skipped and their rows left as they are. Each expert runs only on the robots whose decision
  // gives it a non-zero weight (argmax: its own robots), so the cost is one expert per robot,
  // not all of them. Every active robot must have a decision.
  void ComputeActions(const env::LocomotionEnv& env, std::span<const float> observations,
                      std::span<float> actions);

  const hrl::Decision& decision(int i) const { return decisions_[i]; }
  const hrl::DecisionClock& clock(int i) const { return clocks_[i]; }
  // The expert of robot i's last decision (-1 before its first decision of an episode).
  int previous_expert(int i) const { return previous_expert_[i]; }
  void set_previous_expert(int i, int expert) { previous_expert_[i] = expert; }

  // The joint-row history of the "paper_history" observation (empty for the others): per robot,
  // the rows pushed so far this episode and the last ones. For checkpoints (train-high resume).
  std::vector<float> SaveHistory() const;
  // Restores SaveHistory()'s values; throws mtac::Error when their count does not fit.
  void LoadHistory(std::span<const float> saved);

 private:
  std::shared_ptr<const ExpertSet> experts_;
  hrl::ControllerConfig config_;
  int num_robots_;
  double dt_s_;
  int action_size_;
  hrl::HighLevelObservation observation_;
  std::vector<policy::PolicyInference> inference_;  // one per expert
  std::vector<std::vector<float>> expert_actions_;  // per expert (num_robots x action_size)
  std::vector<const float*> expert_rows_;           // (num_experts) scratch
  std::vector<float> gathered_observations_;        // (num_robots x observation size) scratch
  std::vector<float> gathered_actions_;             // (num_robots x action_size) scratch
  std::vector<int> expert_robots_;                  // (num_robots) scratch
  std::vector<hrl::DecisionClock> clocks_;
  std::vector<hrl::Decision> decisions_;
  std::vector<int> previous_expert_;
  std::vector<float> high_observations_;  // (num_robots x high_observation_size)
  std::vector<int> due_;
  // "paper_history": a ring of the last history_length_ joint rows (2n values: the experts'
  // scaled joint positions and velocities) per robot, and how many were pushed this episode.
  int history_length_ = 0;
  int joint_row_size_ = 0;
  std::vector<float> history_;                  // (num_robots x history_length_ x joint_row_size_)
  std::vector<long> history_count_;             // (num_robots)
  mutable std::vector<float> history_scratch_;  // (num_history_samples x joint_row_size_); one
                                                // thread builds observations at a time
  void PushHistory(int i, std::span<const float> low_observation);
};

}  // namespace mtac::hrl
