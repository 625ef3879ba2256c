#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac play`: run a trained policy with a fixed command and write rollouts and a gait diagram.
void AddPlayCommand(CLI::App& app);
// `mtac plot-training`: training curves of one or more policy files.
void AddPlotTrainingCommand(CLI::App& app);
}  // namespace mtac::cli
