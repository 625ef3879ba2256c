#include "rl/ppo.h"

#include <algorithm>
#include <bit>
#include <numeric>

#include "core/error.h"
#include "core/mpi_world.h"
#include "core/phase_profile.h"
#include "core/sha256.h"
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

// Floats per environment in ExchangeRollout's buffer: T records of (observation, action, mean,
// reward, value, log-probability, done, time-out), then the last observation.
int64_t RolloutRecordFloats(const RolloutStorage& s) {
  return static_cast<int64_t>(s.num_steps()) * (s.observation_size() + 2 * s.action_size() + 5) +
         s.observation_size();
}

int ShardRows(const PpoConfig& config, int num_envs) {
  const int env_rows = (num_envs + config.num_work_shards - 1) / config.num_work_shards;
  return std::max(1, std::min(config.gradient_chunk_rows, std::max(env_rows, 1)));
}

}  // namespace

Ppo::Ppo(const PpoConfig& config, int num_envs, int observation_size, int action_size,
         uint64_t seed, int num_threads, DataParallel parallel)
    : config_(config),
      parallel_(parallel),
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
  const int S = config.num_work_shards;
  LocalEnvs(S, num_envs, parallel, first_local_env_, num_local_envs_);  // checks the ranks
  first_local_shard_ = S * parallel.rank / parallel.size;
  end_local_shard_ = S * (parallel.rank + 1) / parallel.size;
  for (int r = 0; r < parallel.size; ++r)
    shards_per_rank_.push_back(S * (r + 1) / parallel.size - S * r / parallel.size);
  for (int s = first_local_shard_; s < end_local_shard_; ++s)
    local_gradients_.push_back(shards_[s]->gradient());
  for (int r = 0; r < parallel.size; ++r) {
    int first, count;
    LocalEnvs(S, num_envs, {r, parallel.size}, first, count);
    exchange_counts_.push_back(count * RolloutRecordFloats(storage_));
  }
  ThrowUnless(num_local_envs_ > 0,
              "PPO: a rank without environments (env.num_envs = " + std::to_string(num_envs) +
                  " for " + std::to_string(parallel.size) + " ranks)");
}

void Ppo::ShardRange(int shard, int64_t total, int64_t& first, int64_t& count) const {
  const int64_t n = num_shards();
  first = total * shard / n;
  count = total * (shard + 1) / n - first;
}

void Ppo::LocalEnvs(int num_work_shards, int num_envs, const DataParallel& parallel, int& first,
                    int& count) {
  ThrowUnless(parallel.size >= 1 && parallel.rank >= 0 && parallel.rank < parallel.size,
              "PPO: bad data-parallel rank");
  ThrowUnless(num_work_shards >= parallel.size,
              "ppo.num_work_shards = " + std::to_string(num_work_shards) + " is smaller than the " +
                  std::to_string(parallel.size) +
                  " ranks of this mpirun: each rank computes at least one shard");
  // The environments of shards [S r / N, S (r + 1) / N), shard s holding [E s / S, E (s + 1) / S).
  const int64_t S = num_work_shards, E = num_envs;
  const int64_t first_shard = S * parallel.rank / parallel.size;
  const int64_t end_shard = S * (parallel.rank + 1) / parallel.size;
  first = static_cast<int>(E * first_shard / S);
  count = static_cast<int>(E * end_shard / S - first);
}

void Ppo::Act(int step) {
  std::copy(model_.action_std(), model_.action_std() + model_.action_size(),
            storage_.action_std.begin());
  pool_.ParallelFor(end_local_shard_ - first_local_shard_, [&](int k) {
    const int s = first_local_shard_ + k;
    int64_t first, count;
    ShardRange(s, storage_.num_envs(), first, count);
    shards_[s]->Act(model_, storage_, step, static_cast<int>(first), static_cast<int>(count));
  });
}

void Ppo::ExchangeRollout() {
  if (parallel_.size == 1) return;
  RolloutStorage& s = storage_;
  const int T = s.num_steps(), E = s.num_envs();
  const int obs = s.observation_size(), act = s.action_size();
  const int64_t per_env = RolloutRecordFloats(s);
  exchange_.resize(static_cast<size_t>(E) * per_env);
  const auto pack = [&](int env, bool in) {  // in: storage -> buffer
    float* at = exchange_.data() + static_cast<size_t>(env) * per_env;
    const auto move = [&](float* storage_value, int n) {
      if (in)
        std::copy_n(storage_value, n, at);
      else
        std::copy_n(at, n, storage_value);
      at += n;
    };
    const auto move_flag = [&](uint8_t& flag) {
      if (in)
        *at = flag;
      else
        flag = static_cast<uint8_t>(*at);
      ++at;
    };
    for (int t = 0; t < T; ++t) {
      const int64_t row = static_cast<int64_t>(t) * E + env;
      move(s.observation(row), obs);
      move(s.action(row), act);
      move(s.action_mean(row), act);
      move(&s.rewards[row], 1);
      move(&s.values[row], 1);
      move(&s.log_probs[row], 1);
      move_flag(s.dones[row]);
      move_flag(s.time_outs[row]);
    }
    move(s.last_observations.data() + static_cast<size_t>(env) * obs, obs);
  };
  for (int i = 0; i < num_local_envs_; ++i) pack(first_local_env_ + i, true);
  mpi::AllGatherInPlace(exchange_.data(), exchange_counts_);
  for (int env = 0; env < E; ++env)
    if (env < first_local_env_ || env >= first_local_env_ + num_local_envs_) pack(env, false);
}

void Ppo::CheckReplicasAgree() const {
  if (parallel_.size == 1) return;
  Sha256 hash;
  hash.Update(model_.params(), sizeof(float) * model_.flat_size());
  hash.Update(optimizer_.exp_avg(), sizeof(float) * optimizer_.size());
  hash.Update(optimizer_.exp_avg_sq(), sizeof(float) * optimizer_.size());
  hash.Update(&learning_rate_, sizeof(learning_rate_));
  if (const int r = mpi::FirstRankDiffering(hash.HexDigest()); r >= 0)
    throw mpi::AgreedError("data-parallel training: rank " + std::to_string(r) +
                           "'s parameters or optimizer state differ from rank 0's (a bug, or "
                           "ranks of different mtac builds)");
}

void Ppo::ExchangeActionNoiseStreams() {
  if (parallel_.size == 1) return;
  std::vector<uint64_t> mine;
  for (int s = first_local_shard_; s < end_local_shard_; ++s) {
    const Rng& rng = shards_[s]->action_noise_rng();
    const Rng::State state = rng.state();
    mine.insert(mine.end(), state.begin(), state.end());
    mine.push_back(rng.has_cached_normal());
    mine.push_back(std::bit_cast<uint64_t>(rng.cached_normal()));
  }
  const std::vector<uint64_t> all = mpi::AllGather(mine);
  for (int s = 0; s < num_shards(); ++s) {
    const uint64_t* v = all.data() + static_cast<size_t>(s) * 6;
    Rng& rng = shards_[s]->action_noise_rng();
    rng.set_state({v[0], v[1], v[2], v[3]});
    rng.set_cached_normal(v[4] != 0, std::bit_cast<double>(v[5]));
  }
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
  if (parallel_.size == 1) {
    std::fill(gradient_.begin(), gradient_.end(), 0.0f);
    for (const auto& shard : shards_) {
      const float* g = shard->gradient();
      Eigen::Map<Eigen::VectorXf>(gradient_.data(), gradient_.size()) +=
          Eigen::Map<const Eigen::VectorXf>(g, gradient_.size());
      sums.Add(shard->loss_sums());
    }
    return sums;
  }
  // The same additions across ranks: gradients elementwise in shard order, loss sums in shard
  // order after an exchange.
  std::vector<double>& mine = loss_exchange_;
  mine.clear();
  for (int s = first_local_shard_; s < end_local_shard_; ++s) {
    const LossSums& l = shards_[s]->loss_sums();
    mine.insert(mine.end(), {l.surrogate, l.value, l.kl});
  }
  mpi::OrderedSum(local_gradients_, shards_per_rank_, static_cast<int64_t>(gradient_.size()),
                  gradient_.data());
  const std::vector<double> all = mpi::AllGather(mine);
  for (size_t at = 0; at < all.size(); at += 3) sums.Add({all[at], all[at + 1], all[at + 2]});
  return sums;
}

void Ppo::set_phase_profile(PhaseProfile* profile) {
  profile_ = profile;
  for (auto& shard : shards_) shard->set_timing(profile != nullptr);
}

MinibatchLoss Ppo::ComputeMinibatchGradient(const int64_t* indices, int minibatch_size) {
  pool_.ParallelFor(end_local_shard_ - first_local_shard_, [&](int k) {
    const int s = first_local_shard_ + k;
    int64_t first, count;
    ShardRange(s, minibatch_size, first, count);
    shards_[s]->AccumulateMinibatchGradient(model_, storage_, config_, indices + first,
                                            static_cast<int>(count), minibatch_size);
  });
  if (profile_) {
    for (int s = first_local_shard_; s < end_local_shard_; ++s) {
      ShardTimes& t = shards_[s]->times();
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
  if (!replicas_checked_) {  // after initialisation or a resume, before the first step
    CheckReplicasAgree();
    replicas_checked_ = true;
  }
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
#ifndef NDEBUG
  CheckReplicasAgree();
#endif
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
