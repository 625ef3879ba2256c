#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {

// `mtac evaluate --config configs/sweeps/NAME.yaml [--profile P] [--out FILE]`.
void AddEvaluateCommand(CLI::App& app);

}  // namespace mtac::cli
