#pragma once
// rsl_rl's PPO algorithm (v1.0.2) on one process: the actor-critic, its Adam optimiser, the
// rollout storage and the update. The environment loop lives in OnPolicyRunner; this class only
// sees observations, actions and rewards in its storage, so it is driven directly in tests and
// benchmarks. Batched work is split into config.num_work_shards fixed parts run on a thread
// pool; results are bit-identical for any thread count.
//
// Data-parallel (docs/cluster.md): under `mpirun -np N` each rank owns a contiguous range of the
// shards, and with them their environments. A rank acts for its own environments, the rollout is
// then exchanged (every rank holds all of it), each rank computes its shards' part of every
// minibatch gradient, and the shard gradients are summed in shard order (mpi::OrderedSum). Every
// rank so takes the same steps, and N ranks give the bits of one process with the same shards.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/thread_pool.h"
#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/ppo_config.h"
#include "rl/ppo_shard.h"
#include "rl/rollout_storage.h"

namespace mtac {
struct PhaseProfile;
}

namespace mtac::rl {

// Means over all gradient steps of one Update().
struct UpdateStats {
  double mean_surrogate_loss = 0.0;
  double mean_value_loss = 0.0;
  double mean_entropy = 0.0;   // of the policy, per sample (summed over actions)
  double mean_kl = 0.0;        // minibatch KL before each step
  double learning_rate = 0.0;  // after the last step
  int num_gradient_steps = 0;
};

// The loss terms of one minibatch (means over its samples) and its KL before the step.
struct MinibatchLoss {
  double surrogate = 0.0;
  double value = 0.0;
  double entropy = 0.0;
  double kl = 0.0;
  // surrogate + value_loss_coef * value - entropy_coef * entropy, the loss that is minimised.
  double Total(const PpoConfig& config) const {
    return surrogate + config.value_loss_coef * value - config.entropy_coef * entropy;
  }
};

// This process's place in a data-parallel run: rank `rank` of `size` (one process: 0 of 1).
struct DataParallel {
  int rank = 0;
  int size = 1;
};

class Ppo {
 public:
  // Streams: MakeRng(seed, "actor_init"), "critic_init", "minibatch_permutation", and
  // ("action_noise", shard) for each shard.
  Ppo(const PpoConfig& config, int num_envs, int observation_size, int action_size, uint64_t seed,
      int num_threads, DataParallel parallel = {});

  // The environments rank parallel.rank collects when num_envs are split over the ranks by
  // their shards: [first, first + count). Throws mtac::Error when there are fewer shards than
  // ranks (each rank computes at least one).
  static void LocalEnvs(int num_work_shards, int num_envs, const DataParallel& parallel, int& first,
                        int& count);
  // The environments whose collection this rank does: [first_local_env(), + num_local_envs()).
  int first_local_env() const { return first_local_env_; }
  int num_local_envs() const { return num_local_envs_; }
  const DataParallel& parallel() const { return parallel_; }

  // Collection, step `step`: reads storage observations of that step, writes actions (the
  // ones to apply), means, log-probabilities and values (this rank's environments).
  void Act(int step);
  // After collection: every rank's rows of the rollout (observations, actions, means, rewards,
  // dones, time-outs, values, log-probabilities, last observations) on every rank. Nothing to do
  // for one process.
  void ExchangeRollout();
  // Before a checkpoint: the action-noise streams of every shard, advanced by their owners, on
  // every rank.
  void ExchangeActionNoiseStreams();
  // Data-parallel: whether every rank holds the same parameters, Adam moments and learning rate
  // (a hash of them compared with rank 0's); throws mpi::AgreedError on every rank if not. Update
  // checks before its first step, and after every update in debug builds. The replicas are equal
  // by construction (same seed, same steps), so the parameters are never broadcast.
  void CheckReplicasAgree() const;
  // Time-out bootstrapping for step `step`: r += gamma V(s_t) where time_outs is 1.
  void ProcessTimeOuts(int step, const uint8_t* time_outs);
  // V(s_T) of storage.last_observations, GAE returns and normalised advantages.
  void ComputeReturns();
  // num_learning_epochs x num_mini_batches gradient steps over the stored rollout (the Gaussian
  // policy's gradient, ComputeMinibatchGradient).
  UpdateStats Update();
  // The gradient of one minibatch: d loss / d params (flat, model().flat_size()) of the stored
  // transitions indices[0, count) into the learner's gradient buffer, and the loss terms.
  using MinibatchGradient = std::function<MinibatchLoss(const int64_t* indices, int count)>;
  // rsl_rl's update loop, for any policy on this model: one random permutation of the stored
  // transitions per iteration (the "minibatch_permutation" stream), reused for every epoch; per
  // minibatch `minibatch_gradient` into `gradient`, the adaptive learning rate, the gradient-norm
  // clip and an Adam step.
  UpdateStats Update(const MinibatchGradient& minibatch_gradient, std::span<float> gradient);

  // gradient() <- d MinibatchLoss::Total / d params for the samples storage rows
  // indices[0, minibatch_size), computed by all shards and reduced; returns the loss terms.
  MinibatchLoss ComputeMinibatchGradient(const int64_t* indices, int minibatch_size);
  // The summed gradient of the last ComputeMinibatchGradient, flat parameter layout.
  const float* gradient() const { return gradient_.data(); }

  // Deterministic actions (the policy mean), actions (count x action_size), for observations
  // (count x observation_size); the rows are split over the shards like a rollout step.
  void ComputeActionMeans(const float* observations, int count, float* actions);

  const PpoConfig& config() const { return config_; }
  RolloutStorage& storage() { return storage_; }
  const RolloutStorage& storage() const { return storage_; }
  ActorCritic& model() { return model_; }
  const ActorCritic& model() const { return model_; }
  Adam& optimizer() { return optimizer_; }
  const Adam& optimizer() const { return optimizer_; }
  double learning_rate() const { return learning_rate_; }
  void set_learning_rate(double lr) { learning_rate_ = lr; }
  int num_shards() const { return static_cast<int>(shards_.size()); }
  Rng& permutation_rng() { return permutation_rng_; }
  const Rng& permutation_rng() const { return permutation_rng_; }
  Rng& action_noise_rng(int shard) { return shards_[shard]->action_noise_rng(); }
  const Rng& action_noise_rng(int shard) const { return shards_[shard]->action_noise_rng(); }
  int num_threads() const { return pool_.num_threads(); }
  // Times the update's phases into `profile` (core/phase_profile.h) from now on; null stops it.
  void set_phase_profile(PhaseProfile* profile);

 private:
  // Rows [first, first + count) of shard `shard` when `total` rows are split into shards.
  void ShardRange(int shard, int64_t total, int64_t& first, int64_t& count) const;
  // The one place where shard gradients and loss sums are combined (in shard order) into
  // gradient_ and the returned sums; a data-parallel version would all-reduce here.
  LossSums ReduceShardResults();

  PpoConfig config_;
  DataParallel parallel_;
  int first_local_shard_ = 0, end_local_shard_ = 0;  // the shards this rank computes
  int first_local_env_ = 0, num_local_envs_ = 0;
  std::vector<float> exchange_;                // ExchangeRollout's buffer
  std::vector<int64_t> exchange_counts_;       // its floats from each rank
  std::vector<int> shards_per_rank_;           // for mpi::OrderedSum
  std::vector<const float*> local_gradients_;  // this rank's shard gradient buffers
  std::vector<double> loss_exchange_;          // this rank's shard loss sums, per minibatch
  bool replicas_checked_ = false;
  ActorCritic model_;
  Adam optimizer_;
  RolloutStorage storage_;
  double learning_rate_ = 0.0;
  Rng permutation_rng_;
  std::vector<std::unique_ptr<PpoShard>> shards_;
  ThreadPool pool_;
  AlignedFloats gradient_;            // summed gradient, flat parameter layout
  std::vector<int64_t> permutation_;  // (num_mini_batches * minibatch_size)
  PhaseProfile* profile_ = nullptr;
};

// ActorCriticShape from the config's network settings and the environment's sizes.
ActorCriticShape MakeActorCriticShape(const PpoConfig& config, int observation_size,
                                      int action_size);

}  // namespace mtac::rl
