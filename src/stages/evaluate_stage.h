#pragma once
// Stage 4, `mtac evaluate`: the sweep of policies x terrain types x difficulty scales x commanded
// speeds x trials on the evaluation rows, and of policies x speeds x trials on the integrated test
// map (protocol: docs/evaluation.md). Writes one file (schema "mtac.evaluation"): a per-trial
// results table and every trial's rollout. Results do not depend on the thread count.

#include <filesystem>
#include <string>

#include "core/provenance.h"
#include "eval/sweep_config.h"

namespace mtac::stages {

inline constexpr char kEvaluationSchema[] = "mtac.evaluation";
inline constexpr int64_t kEvaluationSchemaVersion = 1;
// 2: commands logged as observed; 3: NaN tracking errors for a trial without a live step
inline constexpr int64_t kEvaluateStageVersion = 4;

struct EvaluateOptions {
  std::filesystem::path out;  // artifacts/eval/NAME.h5
  int num_threads = 2;
  bool quiet = false;  // no per-group progress lines
};

struct EvaluateSummary {
  int num_trials = 0;
  int num_successes = 0;
  double wall_time_s = 0.0;
};

// The provenance header of the evaluation file of this sweep (inputs: the policy files, then the
// terrain files, that its trials use).
ArtifactHeader EvaluateHeader(const eval::SweepConfig& config, const std::string& config_yaml);

// Checks every policy and terrain file (existence, schema, courses for every requested type and
// scale) before any trial runs; errors name the file, policy or key.
EvaluateSummary RunEvaluate(const eval::SweepConfig& config, const std::string& config_yaml,
                            const EvaluateOptions& options);

}  // namespace mtac::stages
