#pragma once
// Stage 3, `mtac train-high` (Algorithm 2): PPO over the MTAC controller's high-level decisions
// with the experts frozen, on courses of the terrain files in episodes.terrain_files, writing
// artifacts/policies/NAME.h5 (schema mtac.high_policy) every save_interval iterations and at the
// end, and NAME_log.csv beside it. docs/high_level.md describes the semi-MDP learner.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "core/config_recipe.h"
#include "core/provenance.h"
#include "hrl/train_high_config.h"
#include "rl/ppo.h"

namespace mtac::rl {
class RolloutStorage;
}

namespace mtac::stages {

struct TrainHighOptions {
  std::filesystem::path out;                // the high-level policy file
  bool resume = false;                      // continue from `out` (only train.* may differ)
  int num_threads = 2;                      // results do not depend on it
  bool quiet = false;                       // no progress lines
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop after the iteration
  ConfigRecipe recipe;  // how the config was composed (--profile, --set), recorded in the file
  // Sees each iteration's recorded decisions (rows k * num_robots + robot; rewards R_k with any
  // time-out bootstrap, dones, values V(s_k)) before returns are computed. For tests.
  std::function<void(const rl::RolloutStorage&)> on_rollout;
  // Under mpirun (docs/cluster.md): this rank's place, as for train-expert.
  rl::DataParallel parallel;
};

struct TrainHighSummary {
  int64_t iterations_done = 0;
  bool interrupted = false;
  double wall_time_s = 0.0;
  double final_success_rate = 0.0;  // last iteration, all terrain groups
  double final_mean_return = 0.0;
  std::vector<double> final_expert_shares;  // share of control steps per expert, last iteration
};

TrainHighSummary RunTrainHigh(const hrl::TrainHighConfig& config, const std::string& config_yaml,
                              const TrainHighOptions& options);

}  // namespace mtac::stages
