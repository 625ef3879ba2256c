#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac view`: a self-contained HTML replay of one recorded trial (view/replay_page.h).
void AddViewCommand(CLI::App& app);
}  // namespace mtac::cli
