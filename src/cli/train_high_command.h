#pragma once
// `mtac train-high`: train the MTAC high-level policy over frozen experts (stage 3).

#include <CLI/CLI.hpp>

namespace mtac::cli {

void AddTrainHighCommand(CLI::App& app);

}  // namespace mtac::cli
