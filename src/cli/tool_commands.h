#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac robot-info`: the body and joint tree, DOF order, mass and standing height of a URDF.
void AddRobotInfoCommand(CLI::App& app);
// `mtac bench sim|nn`: the simulator and learner benchmarks.
void AddBenchCommand(CLI::App& app);
}  // namespace mtac::cli
