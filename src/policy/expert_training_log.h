#pragma once
// The columns of an expert's (or the generalist's) training log, /log in its policy file and
// NAME_log.csv beside it (docs/artifacts.md), and one iteration's row of them.

#include <string>
#include <vector>

#include "env/locomotion_env.h"
#include "rl/on_policy_runner.h"

namespace mtac::policy {

// The column names for a curriculum of `num_levels` terrain levels.
std::vector<std::string> ExpertLogColumns(int num_levels);

// One iteration's row: the runner's statistics `it`, the environment's `s` (env::LocomotionEnv::
// TakeStatistics), per control step of dt_s.
std::vector<double> ExpertLogRow(const rl::IterationStats& it, const env::EnvStatistics& s,
                                 double dt_s, double wall_time_s);

}  // namespace mtac::policy
