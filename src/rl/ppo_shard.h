#pragma once
// One fixed part of PPO's batched work: a contiguous block of environments during collection, and
// a contiguous block of each minibatch during the update. A shard has its own network workspaces,
// its own action-noise stream and its own gradient buffer, so shards run on any thread and their
// results are combined in shard order (Ppo::ReduceShardResults) independently of thread count.

#include <cstdint>

#include "core/rng.h"
#include "rl/actor_critic.h"
#include "rl/gaussian.h"
#include "rl/mlp.h"
#include "rl/mlp_bf16.h"
#include "rl/ppo_config.h"
#include "rl/rollout_storage.h"

namespace mtac::rl {

// Loss sums over a shard's samples (divide by the minibatch size for means).
struct LossSums {
  double surrogate = 0.0;
  double value = 0.0;
  double kl = 0.0;
  void Add(const LossSums& other) {
    surrogate += other.surrogate;
    value += other.value;
    kl += other.kl;
  }
};

// Thread time of a shard's gradient work, while timing is on (core/phase_profile.h).
struct ShardTimes {
  double total_s = 0.0;
  double forward_s = 0.0;
  double loss_s = 0.0;
  double backward_s = 0.0;
};

class PpoShard {
 public:
  // With `bf16`, the update's products run in bf16 (PpoConfig::numerics); collection and
  // inference stay float32.
  PpoShard(const ActorCritic& model, int max_rows, Rng action_noise_rng, bool bf16 = false);

  // Collection for rows [first_row, first_row + count) of step `step`: action means from the
  // actor, actions a = mean + std * N(0, 1), their log-probabilities and critic values, written
  // into the storage.
  void Act(const ActorCritic& model, RolloutStorage& storage, int step, int first_env, int count);

  // values[i] = V(observations row i) for rows [first, first + count); observations is
  // (rows x observation_size).
  void EvaluateValues(const ActorCritic& model, const float* observations, int first, int count,
                      float* values);

  // actions (count x action_size) = actor means for observations (count x observation_size).
  void ComputeActionMeans(const ActorCritic& model, const float* observations, int count,
                          float* actions);

  // Zeroes the gradient buffer and loss sums, then accumulates the PPO loss gradient of the
  // samples storage rows indices[0, count), each weighted 1 / minibatch_size, in chunks of at
  // most max_rows. The entropy term (state-independent) is left to the caller.
  void AccumulateMinibatchGradient(const ActorCritic& model, const RolloutStorage& storage,
                                   const PpoConfig& config, const int64_t* indices, int count,
                                   int minibatch_size);

  // Times AccumulateMinibatchGradient into times() from now on (or no longer).
  void set_timing(bool on) { timing_ = on; }
  ShardTimes& times() { return times_; }

  const float* gradient() const { return gradient_.data(); }
  const LossSums& loss_sums() const { return loss_sums_; }
  Rng& action_noise_rng() { return action_noise_rng_; }
  const Rng& action_noise_rng() const { return action_noise_rng_; }

 private:
  void AccumulateChunk(const ActorCritic& model, const RolloutStorage& storage,
                       const PpoConfig& config, const int64_t* indices, int count,
                       int minibatch_size);

  MlpWorkspace actor_workspace_;
  MlpWorkspace critic_workspace_;
  bool bf16_ = false;
  MlpBf16Workspace actor_bf16_;
  MlpBf16Workspace critic_bf16_;
  AlignedFloats observations_;  // (max_rows x observation_size) gathered minibatch rows
  AlignedFloats d_mean_;        // (max_rows x action_size) d loss / d action mean
  AlignedFloats d_value_;       // (max_rows x 1) d loss / d value
  std::vector<double> d_std_;   // (action_size) d loss / d std, accumulated in double
  AlignedFloats gradient_;      // flat, same layout as the parameters
  LossSums loss_sums_;
  GaussianBatchTerms gaussian_;  // std constants of the current minibatch
  Rng action_noise_rng_;
  int max_rows_ = 0;
  bool timing_ = false;
  ShardTimes times_;
};

}  // namespace mtac::rl
