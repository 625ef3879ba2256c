#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac export`: a policy file as ONNX graphs with their deployment contract (deploy/).
void AddExportCommand(CLI::App& app);
}  // namespace mtac::cli
