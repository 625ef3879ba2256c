#include "rl/ppo.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "core/phase_profile.h"
#include "rl/bf16_gemm.h"
#include "rl/gae.h"
#include "rl/gaussian.h"
#include "rl/ppo_loss.h"

namespace mtac::rl {

ActorCriticShape MakeActorCriticShape(const PpoConfig& config, int observation_size,
                                      int action_size) {
  return {observation_size, action_size, config.actor_hidden_dims, config.critic_hidden_dims,
          ParseActivation(config.activation)};
}

namespace {

int ShardRows(const PpoConfig& config, int num_envs) {
  const int env_rows = (num_envs + config.num_work_shards - 1) / config.num_work_shards;
  return std::max(1, std::min(config.gradient_chunk_rows, std::max(env_rows, 1)));
}

}  // namespace

Ppo::Ppo(const PpoConfig& config, int num_envs, int observation_size, int action_size,
         uint64_t seed, int num_threads)
    : config_(config),
      model_(MakeActorCriticShape(config, observation_size, action_size)),
      optimizer_(model_.flat_size()),
      storage_(config.num_steps_per_env, num_envs, observation_size, action_size),
      learning_rate_(config.learning_rate),
      permutation_rng_(MakeRng(seed, "minibatch_permutation")),
      pool_(std::min(num_threads, config.num_work_shards)),
      gradient_(model_.flat_size(), 0.0f) {
  ThrowUnless(num_envs > 0 && observation_size > 0 && action_size > 0,
              "PPO: num_envs, observation size and action size must be positive");
  const int64_t minibatch = storage_.num_transitions() / config.num_mini_batches;
  ThrowUnless(
      minibatch >= config.num_work_shards,
      "PPO: num_envs * num_steps_per_env / num_mini_batches = " + std::to_string(minibatch) +
          " is smaller than num_work_shards = " + std::to_string(config.num_work_shards));
  Rng actor_rng = MakeRng(seed, "actor_init");
  Rng critic_rng = MakeRng(seed, "critic_init");
  model_.Initialize(actor_rng, critic_rng, config.init_noise_std);
  const int rows =
      std::max(ShardRows(config, num_envs), std::min<int>(config.gradient_chunk_rows, minibatch));
  const bool bf16 = config.numerics.precision == "bf16";
  ThrowUnless(!bf16 || bf16::CpuSupported(),
              "ppo.numerics.precision: bf16 needs a CPU with AVX512_BF16, which this one lacks; "
              "use fp32");
  for (int s = 0; s < config.num_work_shards; ++s)
    shards_.push_back(
        std::make_unique<PpoShard>(model_, rows, MakeRng(seed, "action_noise", s), bf16));
  permutation_.resize(static_cast<size_t>(minibatch) * config.num_mini_batches);
}

void Ppo::ShardRange(int shard, int64_t total, int64_t& first, int64_t& count) const {
  const int64_t n = num_shards();
  first = total * shard / n;
  count = total * (shard + 1) / n - first;
}

void Ppo::Act(int step) {
  std::copy(model_.action_std(), model_.action_std() + model_.action_size(),
            storage_.action_std.begin());
  pool_.ParallelFor(num_shards(), [&](int s) {
    int64_t first, count;
    ShardRange(s, storage_.num_envs(), first, count);
    shards_[s]->Act(model_, storage_, step, static_cast<int>(first), static_cast<int>(count));
  });
}

void Ppo::ProcessTimeOuts(int step, const uint8_t* time_outs) {
  const int64_t row0 = static_cast<int64_t>(step) * storage_.num_envs();
  AddTimeOutBootstrap(storage_.num_envs(), time_outs, storage_.values.data() + row0, config_.gamma,
                      storage_.rewards.data() + row0);
}

void Ppo::ComputeReturns() {
  pool_.ParallelFor(num_shards(), [&](int s) {
    int64_t first, count;
    ShardRange(s, storage_.num_envs(), first, count);
    shards_[s]->EvaluateValues(model_, storage_.last_observations.data(), static_cast<int>(first),
                               static_cast<int>(count), storage_.last_values.data());
  });
  GaeInputs in;
  in.num_steps = storage_.num_steps();
  in.num_envs = storage_.num_envs();
  in.rewards = storage_.rewards.data();
  in.dones = storage_.dones.data();
  in.values = storage_.values.data();
  in.last_values = storage_.last_values.data();
  in.gamma = config_.gamma;
  in.lam = config_.lam;
  ComputeGae(in, storage_.advantages.data(), storage_.returns.data());
  NormalizeAdvantages(storage_.advantages.data(), storage_.num_transitions());
}

LossSums Ppo::ReduceShardResults() {
  LossSums sums;
  std::fill(gradient_.begin(), gradient_.end(), 0.0f);
  for (const auto& shard : shards_) {
    const float* g = shard->gradient();
    Eigen::Map<Eigen::VectorXf>(gradient_.data(), gradient_.size()) +=
        Eigen::Map<const Eigen::VectorXf>(g, gradient_.size());
    sums.Add(shard->loss_sums());
  }
  return sums;
}

void Ppo::set_phase_profile(PhaseProfile* profile) {
  profile_ = profile;
  for (auto& shard : shards_) shard->set_timing(profile != nullptr);
}

MinibatchLoss Ppo::ComputeMinibatchGradient(const int64_t* indices, int minibatch_size) {
  pool_.ParallelFor(num_shards(), [&](int s) {
    int64_t first, count;
    ShardRange(s, minibatch_size, first, count);
    shards_[s]->AccumulateMinibatchGradient(model_, storage_, config_, indices + first,
                                            static_cast<int>(count), minibatch_size);
  });
  if (profile_) {
    for (auto& shard : shards_) {
      ShardTimes& t = shard->times();
      profile_->thread(Phase::kGradientThreads) += t.total_s;
      profile_->thread(Phase::kForward) += t.forward_s;
      profile_->thread(Phase::kLoss) += t.loss_s;
      profile_->thread(Phase::kBackward) += t.backward_s;
      t = ShardTimes{};
    }
  }
  const LossSums sums = ReduceShardResults();
  // Entropy bonus -entropy_coef * H, H = sum_j (1/2 + ln(2 pi)/2 + ln std_j) for every sample:
  // d/d std_j = -entropy_coef / std_j.
  const float* std = model_.action_std();
  float* d_std = gradient_.data() + model_.std_offset();
  for (int j = 0; j < model_.action_size(); ++j)
    d_std[j] = static_cast<float>(d_std[j] - config_.entropy_coef / std[j]);
  MinibatchLoss loss;
  loss.surrogate = sums.surrogate / minibatch_size;
  loss.value = sums.value / minibatch_size;
  loss.entropy = GaussianEntropy(std, model_.action_size());
  loss.kl = sums.kl / minibatch_size;
  return loss;
}

UpdateStats Ppo::Update() {
  return Update([this](const int64_t* indices,
                       int count) { return ComputeMinibatchGradient(indices, count); },
                gradient_);
}

UpdateStats Ppo::Update(const MinibatchGradient& minibatch_gradient, std::span<float> gradient) {
  const int64_t total = static_cast<int64_t>(permutation_.size());
  const int minibatch = static_cast<int>(total / config_.num_mini_batches);
  // One random permutation per iteration, reused for every epoch (rsl_rl's mini_batch_generator).
  std::iota(permutation_.begin(), permutation_.end(), int64_t{0});
  for (int64_t i = total - 1; i > 0; --i)
    std::swap(permutation_[i], permutation_[permutation_rng_.UniformInt(0, i)]);

  UpdateStats stats;
  PhaseLaps laps(profile_);
  for (int epoch = 0; epoch < config_.num_learning_epochs; ++epoch) {
    for (int m = 0; m < config_.num_mini_batches; ++m) {
      const int64_t* indices = permutation_.data() + static_cast<int64_t>(m) * minibatch;
      const MinibatchLoss loss = minibatch_gradient(indices, minibatch);
      laps.Lap(Phase::kGradient);
      if (config_.schedule == "adaptive")
        learning_rate_ = AdaptLearningRate(learning_rate_, loss.kl, config_.desired_kl);
      ClipGradientNorm(gradient.data(), gradient.size(), config_.max_grad_norm);
      optimizer_.Step(model_.params(), gradient.data(), learning_rate_);
      laps.Lap(Phase::kOptimizer);

      stats.mean_surrogate_loss += loss.surrogate;
      stats.mean_value_loss += loss.value;
      stats.mean_entropy += loss.entropy;
      stats.mean_kl += loss.kl;
      ++stats.num_gradient_steps;
    }
  }
  const double n = stats.num_gradient_steps;
  stats.mean_surrogate_loss /= n;
  stats.mean_value_loss /= n;
  stats.mean_entropy /= n;
  stats.mean_kl /= n;
  stats.learning_rate = learning_rate_;
  return stats;
}

void Ppo::ComputeActionMeans(const float* observations, int count, float* actions) {
  const int obs_size = model_.shape().observation_size;
  const int act_size = model_.action_size();
  pool_.ParallelFor(num_shards(), [&](int s) {
    int64_t first, rows;
    ShardRange(s, count, first, rows);
    shards_[s]->ComputeActionMeans(model_, observations + first * obs_size, static_cast<int>(rows),
                                   actions + first * act_size);
  });
}

}  // namespace mtac::rl
