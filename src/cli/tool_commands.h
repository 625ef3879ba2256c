#pragma once
#include <CLI/CLI.hpp>

namespace mtac::cli {
// `mtac robot-info`: the body and joint tree, DOF order, mass and standing height of a URDF.
void AddRobotInfoCommand(CLI::App& app);
// `mtac math-env`: the BLAS, LAPACK and Simbody libraries loaded, as artifacts record them.
void AddMathEnvCommand(CLI::App& app);
// `mtac bench sim|nn`: the simulator and learner benchmarks.
void AddBenchCommand(CLI::App& app);
}  // namespace mtac::cli
