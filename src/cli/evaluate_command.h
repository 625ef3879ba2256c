#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {

// `mtac evaluate --config configs/sweeps/NAME.yaml [--profile P] [--out FILE]`.
void AddEvaluateCommand(CLI::App& app);
// `mtac merge-eval`: the shard files of one sweep joined (stages/merge_eval_stage.h).
void AddMergeEvalCommand(CLI::App& app);

}  // namespace mtac::cli
