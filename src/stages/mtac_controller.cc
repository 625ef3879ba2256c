#include "stages/mtac_controller.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/robot_data.h"

namespace mtac::stages {

MtacController::MtacController(std::shared_ptr<const ExpertSet> experts,
                               const hrl::ControllerConfig& config, int num_robots, double dt_s)
    : experts_(std::move(experts)),
      config_(config),
      num_robots_(num_robots),
      dt_s_(dt_s),
      action_size_(experts_->policies.front().action_size),
      observation_(config, experts_->policies.front().action_size,
                   experts_->policies.front().observation_size, experts_->size()),
      clocks_(num_robots),
      decisions_(num_robots),
      previous_expert_(num_robots, -1),
      high_observations_(static_cast<size_t>(num_robots) * observation_.size()) {
  for (const LoadedPolicy& p : experts_->policies) {
    inference_.emplace_back(*p.model, num_robots);
    expert_actions_.emplace_back(static_cast<size_t>(num_robots) * action_size_);
  }
  expert_rows_.resize(experts_->size());
  gathered_observations_.resize(static_cast<size_t>(num_robots) *
                                experts_->policies.front().observation_size);
  gathered_actions_.resize(static_cast<size_t>(num_robots) * action_size_);
  expert_robots_.reserve(num_robots);
  due_.reserve(num_robots);
  for (hrl::Decision& d : decisions_) {
    d.confidences.assign(experts_->size(), 0.0f);
    d.weights.assign(experts_->size(), 0.0f);
  }
}

void MtacController::ResetRobot(int i) {
  clocks_[i].Reset();
  previous_expert_[i] = -1;
}

const std::vector<int>& MtacController::FindDueRobots(const env::LocomotionEnv& env,
                                                      std::span<const float> observations) {
  due_.clear();
  for (int i = 0; i < num_robots_; ++i) {
    if (!clocks_[i].due() || !env.active(i)) continue;
    due_.push_back(i);
    BuildHighObservation(
        env, observations, i,
        std::span<float>(high_observations_)
            .subspan(static_cast<size_t>(i) * observation_.size(), observation_.size()));
  }
  return due_;
}

void MtacController::BuildHighObservation(const env::LocomotionEnv& env,
                                          std::span<const float> observations, int i,
                                          std::span<float> out) const {
  const int obs_size = experts_->policies.front().observation_size;
  const terrain::TerrainMap* map = env.terrain();
  const sim::RobotData& d = env.batch().data(i);
  const Eigen::Vector3d forward = sim::q_GB(d).normalized().toRotationMatrix().col(0);
  observation_.Build(observations.subspan(static_cast<size_t>(i) * obs_size, obs_size),
                     previous_expert_[i], sim::p_GB_G(d), std::atan2(forward.y(), forward.x()),
                     map ? &map->heightfield : nullptr, out);
}

void MtacController::Decide(int i, std::span<const float> high_action) {
  hrl::DecodeDecision(config_, high_action, num_experts(), dt_s_, decisions_[i]);
  clocks_[i].Start(decisions_[i].duration_steps);
  previous_expert_[i] = decisions_[i].expert;
}

void MtacController::ComputeActions(const env::LocomotionEnv& env,
                                    std::span<const float> observations, std::span<float> actions) {
  const size_t obs_size = static_cast<size_t>(experts_->policies.front().observation_size);
  const size_t act_size = static_cast<size_t>(action_size_);
  for (int i = 0; i < num_robots_; ++i)
    if (env.active(i) && (decisions_[i].expert < 0 || decisions_[i].duration_steps <= 0))
      throw Error("MtacController: robot " + std::to_string(i) + " has no decision");
  // Each expert on its robots only: gather their observations, run it, scatter its actions.
  // Inference is row by row (policy_inference.h), so a robot's action does not depend on which
  // other robots share the batch.
  for (int k = 0; k < num_experts(); ++k) {
    expert_robots_.clear();
    for (int i = 0; i < num_robots_; ++i)
      if (env.active(i) && decisions_[i].weights[k] != 0.0f) expert_robots_.push_back(i);
    if (expert_robots_.empty()) continue;
    const int rows = static_cast<int>(expert_robots_.size());
    for (int r = 0; r < rows; ++r)
      std::copy_n(observations.data() + expert_robots_[r] * obs_size, obs_size,
                  gathered_observations_.data() + r * obs_size);
    inference_[k].Act(gathered_observations_.data(), rows, gathered_actions_.data());
    for (int r = 0; r < rows; ++r)
      std::copy_n(gathered_actions_.data() + r * act_size, act_size,
                  expert_actions_[k].data() + expert_robots_[r] * act_size);
  }
  for (int i = 0; i < num_robots_; ++i) {
    if (!env.active(i)) continue;
    // Rows of experts with weight 0 are stale; the mix skips them.
    for (int k = 0; k < num_experts(); ++k)
      expert_rows_[k] = expert_actions_[k].data() + static_cast<size_t>(i) * action_size_;
    hrl::MixExpertActions(decisions_[i].weights, expert_rows_, action_size_,
                          actions.data() + static_cast<size_t>(i) * action_size_);
    clocks_[i].Tick();
  }
}

}  // namespace mtac::stages
