#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac report`: tables, figures and a README from an evaluation file.
void AddReportCommand(CLI::App& app);
}  // namespace mtac::cli
