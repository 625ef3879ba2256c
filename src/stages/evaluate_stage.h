#pragma once
// Stage 4, `mtac evaluate`: the sweep of policies x terrain types x difficulty scales x commanded
// speeds x trials on the evaluation rows, and of policies x speeds x trials on the integrated test
// map (protocol: docs/evaluation.md). Writes one file (schema "mtac.evaluation"): a per-trial
// results table and every trial's rollout (eval/evaluation_file.h). Results do not depend on the
// thread count.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "eval/sweep_config.h"
#include "eval/trial_plan.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {

struct EvaluateOptions {
  std::filesystem::path out;  // artifacts/eval/NAME.h5
  int num_threads = 2;
  bool quiet = false;  // no per-group progress lines
  // Run only shard shard_index of shard_count (every shard_count-th trial of the plan) and write
  // a shard file for merge-eval (eval/evaluation_file.h); 0 of 1 is the whole sweep.
  int shard_index = 0;
  int shard_count = 1;
};

struct EvaluateSummary {
  int num_trials = 0;
  int num_successes = 0;
  double wall_time_s = 0.0;
};

// Checks every policy and terrain file (existence, schema, courses for every requested type and
// scale) before any trial runs; errors name the file, policy or key.
EvaluateSummary RunEvaluate(const eval::SweepConfig& config, const std::string& config_yaml,
                            const EvaluateOptions& options);

// The engine of the sweep (config.trial.engine) as eval::EvaluateHeader and WriteEvaluation
// record it (mjsim::EngineIdentity).
std::string SweepEngineIdentity(const eval::SweepConfig& config);

// The sweep's terrain files, read, and its trial plan (what RunEvaluate runs, in file order).
struct SweepPlan {
  std::map<std::string, std::shared_ptr<const terrain::TerrainMap>> maps;
  std::vector<eval::TrialSpec> specs;
};
SweepPlan PlanSweep(const eval::SweepConfig& config);

}  // namespace mtac::stages
