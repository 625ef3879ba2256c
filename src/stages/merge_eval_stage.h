#pragma once
// `mtac merge-eval`: joins the shard files of one sweep (`mtac evaluate --shard i/N`, written by
// N independent processes: Slurm array jobs, `make -j`) into the evaluation file a single
// `mtac evaluate` would have written: the same trials, rows, rollouts and fingerprint
// (docs/cluster.md). It refuses, with one line naming the file, shards of different sweeps
// (config, seed, inputs, math libraries), a shard count that is not the number of files, a
// missing or repeated shard, trials that do not cover the plan, and inputs that changed since
// the shards ran. Nothing is written unless every check passes.

#include <filesystem>
#include <vector>

namespace mtac::stages {

struct MergeEvalOptions {
  std::vector<std::filesystem::path> shards;
  std::filesystem::path out;
};

// Returns the number of trials written.
int64_t RunMergeEval(const MergeEvalOptions& options);

}  // namespace mtac::stages
