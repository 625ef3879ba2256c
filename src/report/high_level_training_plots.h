#pragma once
// Training curves of a high-level policy file's log (gnuplot PNG): return, success rates,
// falls, time to goal, tracking error, decision duration and each expert's share of the control
// steps, against iteration.

#include <filesystem>

namespace mtac::report {

void WriteHighLevelTrainingCurves(const std::filesystem::path& high_policy,
                                  const std::filesystem::path& png);

}  // namespace mtac::report
