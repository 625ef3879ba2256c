#pragma once
// Stage 2, `mtac train-expert`: PPO on the locomotion environment for one expert (or the
// generalist), writing artifacts/policies/NAME.h5 every save_interval iterations and at the end,
// and its training log as NAME_log.csv beside it.

#include <atomic>
#include <filesystem>
#include <string>

#include "core/config_recipe.h"
#include "core/provenance.h"
#include "policy/train_expert_config.h"
#include "rl/ppo.h"

namespace mtac::stages {

struct TrainExpertOptions {
  std::filesystem::path out;  // the policy file
  // Continue from `out`, a run that this config continues (policy/train_expert_continuation.h).
  bool resume = false;
  int num_threads = 2;                      // results do not depend on it
  bool quiet = false;                       // no progress lines
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop after the iteration
  ConfigRecipe recipe;  // how the config was composed (--profile, --set), recorded in the file
  // Under mpirun (docs/cluster.md): this rank's place. Every rank calls RunTrainExpert; each
  // simulates its block of the robots, rank 0 alone writes. Setup errors are agreed
  // (mpi::AgreedError on every rank); the result is the file one process writes.
  rl::DataParallel parallel;
};

struct TrainExpertSummary {
  int64_t iterations_done = 0;
  bool interrupted = false;
  double wall_time_s = 0.0;
  double final_mean_reward = 0.0;  // per step, last iteration
  double final_terrain_level = 0.0;
  double final_lin_vel_error_mps = 0.0;
};

// The provenance header of the policy file this config trains (inputs: the robot's URDF and the
// terrain file). The training budget (train.*) is not part of its identity, so a finished run can
// be extended by resuming it with a larger max_iterations.

TrainExpertSummary RunTrainExpert(const policy::TrainExpertConfig& config,
                                  const std::string& config_yaml,
                                  const TrainExpertOptions& options);

}  // namespace mtac::stages
