#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac train-expert`: PPO training of a terrain expert or the generalist baseline.
void AddTrainExpertCommand(CLI::App& app);
}  // namespace mtac::cli
