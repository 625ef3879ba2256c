#include "hrl/mtac_controller.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/robot_data.h"

namespace mtac::hrl {

MtacController::MtacController(std::shared_ptr<const ExpertSet> experts,
                               const hrl::ControllerConfig& config, int num_robots, double dt_s)
    : experts_(std::move(experts)),
      config_(config),
      num_robots_(num_robots),
      dt_s_(dt_s),
      action_size_(experts_->policies.front().action_size),
      observation_(config, experts_->policies.front().action_size,
                   experts_->policies.front().observation_size, experts_->size(), dt_s),
      clocks_(num_robots),
      decisions_(num_robots),
      previous_expert_(num_robots, -1),
      high_observations_(static_cast<size_t>(num_robots) * observation_.size()) {
  for (const policy::LoadedPolicy& p : experts_->policies) {
    inference_.emplace_back(*p.model, num_robots);
    expert_actions_.emplace_back(static_cast<size_t>(num_robots) * action_size_);
  }
  expert_rows_.resize(experts_->size());
  gathered_observations_.resize(static_cast<size_t>(num_robots) *
                                experts_->policies.front().observation_size);
  gathered_actions_.resize(static_cast<size_t>(num_robots) * action_size_);
  expert_robots_.reserve(num_robots);
  due_.reserve(num_robots);
  if (observation_.num_history_samples() > 0) {
    joint_row_size_ = 2 * action_size_;
    history_length_ = observation_.num_history_samples() * observation_.history_interval_steps();
    history_.assign(static_cast<size_t>(num_robots) * history_length_ * joint_row_size_, 0.0f);
    history_count_.assign(num_robots, 0);
    history_scratch_.resize(static_cast<size_t>(observation_.num_history_samples()) *
                            joint_row_size_);
  }
  for (hrl::Decision& d : decisions_) {
    d.confidences.assign(experts_->size(), 0.0f);
    d.weights.assign(experts_->size(), 0.0f);
  }
}

void MtacController::ResetRobot(int i) {
  clocks_[i].Reset();
  previous_expert_[i] = -1;
  if (history_length_ > 0) history_count_[i] = 0;
}

// The joint part of the experts' observation row: after v_GB_B, w_GB_B, g_B and the command.
constexpr int kJointRowOffset = 12;

void MtacController::PushHistory(int i, std::span<const float> low) {
  const size_t slot = static_cast<size_t>(history_count_[i] % history_length_);
  std::copy_n(
      low.data() + kJointRowOffset, joint_row_size_,
      history_.data() + (static_cast<size_t>(i) * history_length_ + slot) * joint_row_size_);
  ++history_count_[i];
}

std::vector<float> MtacController::SaveHistory() const {
  std::vector<float> out;
  if (history_length_ == 0) return out;
  out.reserve(history_count_.size() + history_.size());
  for (long c : history_count_) out.push_back(static_cast<float>(c));  // exact below 2^24
  out.insert(out.end(), history_.begin(), history_.end());
  return out;
}

void MtacController::LoadHistory(std::span<const float> saved) {
  if (saved.size() != history_count_.size() + history_.size())
    throw Error("MtacController: saved history has " + std::to_string(saved.size()) +
                " values, expected " + std::to_string(history_count_.size() + history_.size()));
  for (size_t i = 0; i < history_count_.size(); ++i)
    history_count_[i] = static_cast<long>(saved[i]);
  std::copy(saved.begin() + history_count_.size(), saved.end(), history_.begin());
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
  const std::span<const float> low =
      observations.subspan(static_cast<size_t>(i) * obs_size, obs_size);
  std::span<const float> history;
  if (history_length_ > 0) {
    // Row m (1..M) is the one of m x interval control steps ago; before the episode has that
    // many steps, its oldest row (at its first step, the current one).
    const long count = history_count_[i];
    const int interval = observation_.history_interval_steps();
    float* scratch = history_scratch_.data();
    for (int m = 1; m <= observation_.num_history_samples(); ++m) {
      const float* row = low.data() + kJointRowOffset;
      if (count > 0) {
        const long back = std::min<long>(static_cast<long>(m) * interval, count);
        const size_t slot = static_cast<size_t>((count - back) % history_length_);
        row = history_.data() + (static_cast<size_t>(i) * history_length_ + slot) * joint_row_size_;
      }
      std::copy_n(row, joint_row_size_, scratch + static_cast<size_t>(m - 1) * joint_row_size_);
    }
    history = history_scratch_;
  }
  observation_.Build(low, history, previous_expert_[i], sim::p_GB_G(d),
                     std::atan2(forward.y(), forward.x()), map ? &map->heightfield : nullptr, out);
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
    if (history_length_ > 0) PushHistory(i, observations.subspan(i * obs_size, obs_size));
    // Rows of experts with weight 0 are stale; the mix skips them.
    for (int k = 0; k < num_experts(); ++k)
      expert_rows_[k] = expert_actions_[k].data() + static_cast<size_t>(i) * action_size_;
    hrl::MixExpertActions(decisions_[i].weights, expert_rows_, action_size_,
                          actions.data() + static_cast<size_t>(i) * action_size_);
    clocks_[i].Tick();
  }
}

}  // namespace mtac::hrl
