#include "rl/ppo_shard.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/phase_profile.h"
#include "rl/gaussian.h"
#include "rl/ppo_loss.h"

namespace mtac::rl {

PpoShard::PpoShard(const ActorCritic& model, int max_rows, Rng action_noise_rng, bool bf16)
    : actor_workspace_(model.actor().shape(), max_rows),
      critic_workspace_(model.critic().shape(), max_rows),
      bf16_(bf16),
      observations_(static_cast<size_t>(max_rows) * model.shape().observation_size),
      d_mean_(static_cast<size_t>(max_rows) * model.action_size()),
      d_value_(max_rows),
      d_std_(model.action_size()),
      gradient_(model.flat_size(), 0.0f),
      gaussian_(model.action_size()),
      action_noise_rng_(action_noise_rng),
      max_rows_(max_rows) {}

void PpoShard::Act(const ActorCritic& model, RolloutStorage& storage, int step, int first_env,
                   int count) {
  const int obs_size = model.shape().observation_size;
  const int act_size = model.action_size();
  const int64_t first_row = static_cast<int64_t>(step) * storage.num_envs() + first_env;
  const float* std = model.action_std();
  for (int start = 0; start < count; start += max_rows_) {
    const int rows = std::min(max_rows_, count - start);
    const int64_t row0 = first_row + start;
    const ConstMatrixMap obs(storage.observation(row0), rows, obs_size);
    model.actor().Forward(model.params(), obs, actor_workspace_);
    model.critic().Forward(model.params(), obs, critic_workspace_);
    const ConstMatrixMap means = actor_workspace_.output();
    const ConstMatrixMap values = critic_workspace_.output();
    for (int r = 0; r < rows; ++r) {
      float* mean = storage.action_mean(row0 + r);
      float* action = storage.action(row0 + r);
      for (int j = 0; j < act_size; ++j) {
        mean[j] = means(r, j);
        action[j] = static_cast<float>(mean[j] + std[j] * action_noise_rng_.Normal());
      }
      storage.log_probs[row0 + r] =
          static_cast<float>(GaussianLogProb(action, mean, std, act_size));
      storage.values[row0 + r] = values(r, 0);
    }
  }
}

void PpoShard::EvaluateValues(const ActorCritic& model, const float* observations, int first,
                              int count, float* values) {
  const int obs_size = model.shape().observation_size;
  for (int start = 0; start < count; start += max_rows_) {
    const int rows = std::min(max_rows_, count - start);
    const int64_t row0 = first + start;
    const ConstMatrixMap obs(observations + row0 * obs_size, rows, obs_size);
    model.critic().Forward(model.params(), obs, critic_workspace_);
    for (int r = 0; r < rows; ++r) values[row0 + r] = critic_workspace_.output()(r, 0);
  }
}

void PpoShard::ComputeActionMeans(const ActorCritic& model, const float* observations, int count,
                                  float* actions) {
  const int obs_size = model.shape().observation_size;
  const int act_size = model.action_size();
  for (int start = 0; start < count; start += max_rows_) {
    const int rows = std::min(max_rows_, count - start);
    const ConstMatrixMap obs(observations + static_cast<size_t>(start) * obs_size, rows, obs_size);
    model.actor().Forward(model.params(), obs, actor_workspace_);
    std::memcpy(actions + static_cast<size_t>(start) * act_size, actor_workspace_.output().data(),
                sizeof(float) * rows * act_size);
  }
}

void PpoShard::AccumulateMinibatchGradient(const ActorCritic& model, const RolloutStorage& storage,
                                           const PpoConfig& config, const int64_t* indices,
                                           int count, int minibatch_size) {
  const ScopedThreadTime timer(timing_ ? &times_.total_s : nullptr);
  std::fill(gradient_.begin(), gradient_.end(), 0.0f);
  std::fill(d_std_.begin(), d_std_.end(), 0.0);
  if (bf16_) {  // the parameters changed since the last minibatch
    actor_bf16_.PackWeights(model.actor(), model.params());
    critic_bf16_.PackWeights(model.critic(), model.params());
  }
  loss_sums_ = {};
  gaussian_.Set(model.action_std(), storage.action_std.data());
  for (int start = 0; start < count; start += max_rows_)
    AccumulateChunk(model, storage, config, indices + start, std::min(max_rows_, count - start),
                    minibatch_size);
  float* d_std = gradient_.data() + model.std_offset();
  for (int j = 0; j < model.action_size(); ++j) d_std[j] = static_cast<float>(d_std_[j]);
}

void PpoShard::AccumulateChunk(const ActorCritic& model, const RolloutStorage& storage,
                               const PpoConfig& config, const int64_t* indices, int rows,
                               int minibatch_size) {
  const int obs_size = model.shape().observation_size;
  const int act_size = model.action_size();
  // 1. Gather the chunk's observations and run both networks.
  for (int r = 0; r < rows; ++r)
    std::memcpy(observations_.data() + static_cast<size_t>(r) * obs_size,
                storage.observation(indices[r]), sizeof(float) * obs_size);
  const ConstMatrixMap obs(observations_.data(), rows, obs_size);
  auto lap = timing_ ? PhaseClock::now() : PhaseClock::time_point{};
  const auto add_lap = [&](double& slot) {
    if (!timing_) return;
    const auto now = PhaseClock::now();
    slot += SecondsBetween(lap, now);
    lap = now;
  };
  if (bf16_) {
    model.actor().ForwardBf16(model.params(), obs, actor_workspace_, actor_bf16_);
    model.critic().ForwardBf16(model.params(), obs, critic_workspace_, critic_bf16_);
  } else {
    model.actor().Forward(model.params(), obs, actor_workspace_);
    model.critic().Forward(model.params(), obs, critic_workspace_);
  }
  add_lap(times_.forward_s);
  // 2. Per-sample loss terms and their derivatives with respect to mean, std and value.
  const GaussianBatchTerms& gaussian = gaussian_;
  const double weight = 1.0 / minibatch_size;
  for (int r = 0; r < rows; ++r) {
    const int64_t k = indices[r];
    const float* mean = actor_workspace_.output().data() + static_cast<size_t>(r) * act_size;
    const float* action = storage.action(k);
    // ratio = pi(a | s) / pi_old(a | s) = exp(log pi - log pi_old)
    const double log_prob = gaussian.LogProb(action, mean);
    const double ratio = std::exp(log_prob - storage.log_probs[k]);
    const LossTerm surrogate = ClippedSurrogate(ratio, storage.advantages[k], config.clip_param);
    const double value = critic_workspace_.output()(r, 0);
    const LossTerm value_term = ValueLoss(value, storage.values[k], storage.returns[k],
                                          config.clip_param, config.use_clipped_value_loss);
    loss_sums_.surrogate += surrogate.loss;
    loss_sums_.value += value_term.loss;
    loss_sums_.kl += gaussian.Kl(storage.action_mean(k), mean);
    // d surrogate / d log pi = d surrogate / d ratio * ratio
    float* d_mean = d_mean_.data() + static_cast<size_t>(r) * act_size;
    std::fill_n(d_mean, act_size, 0.0f);
    gaussian.AddLogProbGradient(action, mean, weight * surrogate.derivative * ratio, d_mean,
                                d_std_.data());
    d_value_[r] = static_cast<float>(weight * config.value_loss_coef * value_term.derivative);
  }
  add_lap(times_.loss_s);
  // 3. Back-propagate into this shard's gradient buffer.
  const ConstMatrixMap d_mean(d_mean_.data(), rows, act_size);
  const ConstMatrixMap d_value(d_value_.data(), rows, 1);
  if (bf16_) {
    model.actor().BackwardBf16(model.params(), obs, d_mean, actor_workspace_, actor_bf16_,
                               gradient_.data());
    model.critic().BackwardBf16(model.params(), obs, d_value, critic_workspace_, critic_bf16_,
                                gradient_.data());
  } else {
    model.actor().Backward(model.params(), obs, d_mean, actor_workspace_, gradient_.data());
    model.critic().Backward(model.params(), obs, d_value, critic_workspace_, gradient_.data());
  }
  add_lap(times_.backward_s);
}

}  // namespace mtac::rl
