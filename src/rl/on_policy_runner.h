#pragma once
// rsl_rl's OnPolicyRunner: collects num_steps_per_env steps from a vectorised environment with
// the current policy, then runs the PPO update; one call of RunIteration() is one iteration.
//
//   mtac::rl::PpoConfig config = mtac::config::Load<mtac::rl::PpoConfig>(request);
//   mtac::rl::OnPolicyRunner runner(config, env, seed, num_threads);
//   for (...) { IterationStats s = runner.RunIteration(); ... }
//   mtac::rl::SaveCheckpoint(runner, path, header);   // rl/checkpoint.h

#include <cstdint>
#include <vector>

#include "env/vec_env.h"
#include "rl/episode_stats.h"
#include "rl/ppo.h"

namespace mtac::rl {

struct IterationStats {
  int64_t iteration = 0;             // iterations completed, this one included
  double mean_episode_return = 0.0;  // over the last EpisodeStats::kWindow completed episodes
  double mean_episode_length = 0.0;  // steps, same window
  int episodes_in_window = 0;
  UpdateStats update;              // losses, KL, learning rate
  double mean_action_std = 0.0;    // after the update
  double collection_time_s = 0.0;  // wall time of the rollout (policy + environment)
  double learning_time_s = 0.0;    // wall time of returns and update
  double steps_per_s = 0.0;        // transitions / (collection + learning time)
};

class OnPolicyRunner {
 public:
  // Builds and initialises the learner for env's sizes and resets the environment. Data-parallel
  // (rl/ppo.h): `env` is this rank's block of the batch, the environments of its shards.
  OnPolicyRunner(const PpoConfig& config, env::VecEnv& env, uint64_t seed, int num_threads,
                 DataParallel parallel = {});

  IterationStats RunIteration();

  int64_t iteration() const { return iteration_; }
  void set_iteration(int64_t iteration) { iteration_ = iteration; }
  Ppo& ppo() { return ppo_; }
  const Ppo& ppo() const { return ppo_; }
  env::VecEnv& env() { return env_; }
  EpisodeStats& episode_stats() { return episode_stats_; }
  const EpisodeStats& episode_stats() const { return episode_stats_; }
  // Times collection and learning phase by phase into `profile` (core/phase_profile.h) from now
  // on; the environment times its own step (LocomotionEnv::set_phase_profile). Null stops it.
  void set_phase_profile(PhaseProfile* profile);

 private:
  // Fills the rollout storage from the environment (this rank's rows, then the exchange).
  void Collect();

  env::VecEnv& env_;
  Ppo ppo_;
  EpisodeStats episode_stats_;  // of the whole batch
  int64_t iteration_ = 0;
  PhaseProfile* profile_ = nullptr;
};

}  // namespace mtac::rl
