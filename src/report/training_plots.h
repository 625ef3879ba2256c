#pragma once
// Training curves of a policy file's log (gnuplot PNG): reward per step, velocity tracking errors,
// mean terrain level, episode length and fall rate, swing time, against iteration.

#include <filesystem>
#include <vector>

namespace mtac::report {

// Writes one PNG with a panel per quantity for the given policy files (one curve per policy).
void WriteTrainingCurves(const std::vector<std::filesystem::path>& policies,
                         const std::filesystem::path& png);

}  // namespace mtac::report
