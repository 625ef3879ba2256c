#include "rl/on_policy_runner.h"

#include <chrono>

#include "core/error.h"
#include "core/phase_profile.h"

namespace mtac::rl {

namespace {
double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

OnPolicyRunner::OnPolicyRunner(const PpoConfig& config, env::VecEnv& env, uint64_t seed,
                               int num_threads, DataParallel parallel)
    : env_(env),
      ppo_(config, env.total_envs(), env.observation_size(), env.action_size(), seed, num_threads,
           parallel),
      episode_stats_(env.total_envs()) {
  ThrowUnless(env.first_env() == ppo_.first_local_env() && env.num_envs() == ppo_.num_local_envs(),
              "training: the environment holds robots [" + std::to_string(env.first_env()) + ", " +
                  std::to_string(env.first_env() + env.num_envs()) + ") but rank " +
                  std::to_string(parallel.rank) + " of " + std::to_string(parallel.size) +
                  " collects [" + std::to_string(ppo_.first_local_env()) + ", " +
                  std::to_string(ppo_.first_local_env() + ppo_.num_local_envs()) + ")");
  env_.Reset();
}

void OnPolicyRunner::Collect() {
  RolloutStorage& storage = ppo_.storage();
  const int num_envs = storage.num_envs();
  // This rank's environments: rows [first, first + count) of every step.
  const int first = ppo_.first_local_env(), count = ppo_.num_local_envs();
  const int obs_size = storage.observation_size();
  const size_t obs_count = static_cast<size_t>(count) * obs_size;
  const size_t act_count = static_cast<size_t>(count) * storage.action_size();
  PhaseLaps laps(profile_);
  env_.GetObservations({storage.observation(first), obs_count});
  for (int t = 0; t < storage.num_steps(); ++t) {
    const int64_t row0 = static_cast<int64_t>(t) * num_envs + first;
    laps.Lap(Phase::kCollectionOther);
    ppo_.Act(t);
    laps.Lap(Phase::kPolicyInference);
    float* next_obs = t + 1 < storage.num_steps() ? storage.observation(row0 + num_envs)
                                                  : storage.last_observations.data() +
                                                        static_cast<size_t>(first) * obs_size;
    const size_t n = static_cast<size_t>(count);
    env::StepOutput out{{next_obs, obs_count},
                        {storage.rewards.data() + row0, n},
                        {storage.dones.data() + row0, n},
                        {storage.time_outs.data() + row0, n}};
    env_.Step({storage.action(row0), act_count}, out);
    laps = PhaseLaps(profile_);  // the environment timed its own step
  }
  ppo_.ExchangeRollout();
  // Episode statistics read the rewards before the time-out bootstrap adds to them.
  for (int t = 0; t < storage.num_steps(); ++t) {
    const int64_t row0 = static_cast<int64_t>(t) * num_envs;
    episode_stats_.Record(storage.rewards.data() + row0, storage.dones.data() + row0);
    ppo_.ProcessTimeOuts(t, storage.time_outs.data() + row0);
  }
  laps.Lap(Phase::kCollectionOther);
}

IterationStats OnPolicyRunner::RunIteration() {
  const auto collection_start = std::chrono::steady_clock::now();
  Collect();
  IterationStats stats;
  stats.collection_time_s = SecondsSince(collection_start);
  const auto learning_start = std::chrono::steady_clock::now();
  ppo_.ComputeReturns();
  if (profile_) profile_->wall(Phase::kReturns) += SecondsSince(learning_start);
  stats.update = ppo_.Update();
  stats.learning_time_s = SecondsSince(learning_start);
  stats.iteration = ++iteration_;
  stats.mean_episode_return = episode_stats_.mean_return();
  stats.mean_episode_length = episode_stats_.mean_length();
  stats.episodes_in_window = episode_stats_.window_size();
  stats.mean_action_std = ppo_.model().mean_action_std();
  stats.steps_per_s = static_cast<double>(ppo_.storage().num_transitions()) /
                      (stats.collection_time_s + stats.learning_time_s);
  if (profile_) ++profile_->iterations;
  return stats;
}

void OnPolicyRunner::set_phase_profile(PhaseProfile* profile) {
  profile_ = profile;
  ppo_.set_phase_profile(profile);
}

}  // namespace mtac::rl
