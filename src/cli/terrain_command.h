#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac terrain`: generate a terrain artifact from a terrain config.
void AddTerrainCommand(CLI::App& app);
}  // namespace mtac::cli
