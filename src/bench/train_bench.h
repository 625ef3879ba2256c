#pragma once
// `mtac bench train --config configs/experts/NAME.yaml [--profile P] [--iterations N]`: where
// the time of a training iteration goes, phase by phase (core/phase_profile.h), for the
// train-expert config given. Builds the environment and learner as `mtac train-expert` does,
// runs `warmup_iterations` untimed, then `iterations` timed ones, and prints per phase the mean
// milliseconds per iteration and the share of the iteration (a table, or JSON with --json).
// Nothing is written: the policy is thrown away.

#include "policy/train_expert_config.h"

namespace mtac::bench {

struct TrainBenchOptions {
  int iterations = 5;
  int warmup_iterations = 1;
  int threads = 2;
  bool json = false;
};

// Returns the process exit status (0).
int RunTrainBench(const policy::TrainExpertConfig& config, const TrainBenchOptions& options);

}  // namespace mtac::bench
