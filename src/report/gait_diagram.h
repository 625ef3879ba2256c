#pragma once
// The gait diagram `play --gait-plot` draws: for robot 0 of a recorded rollout, one bar per foot
// for each stance interval of the last `window_s` (gnuplot, report/gnuplot.h).

#include <filesystem>
#include <string>
#include <vector>

#include "eval/rollout_recorder.h"

namespace mtac::report {

void WriteGaitDiagram(const eval::RolloutRecorder& rec, int num_feet,
                      const std::vector<std::string>& foot_names, double dt_s, double window_s,
                      const std::string& title, const std::filesystem::path& png);

}  // namespace mtac::report
