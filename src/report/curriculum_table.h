#pragma once
// Per-level curriculum outcomes at the end of training, read from a policy file's log: for each
// terrain level, the curriculum episodes that ended there over the last iterations, and which
// share of them fell, was promoted and was demoted (docs/findings.md, "Terrain levels").

#include <filesystem>
#include <string>

#include "report/results_table.h"

namespace mtac::report {

// The report's curriculum table sums these last iterations of training.
inline constexpr int kCurriculumTableIterations = 50;

// The table for `policy`'s last `num_last_iterations` iterations (all when fewer). Returns an
// empty table when the log has no per-level outcome columns (files trained before they existed).
// Throws mtac::Error when the file cannot be read.
Table CurriculumOutcomeTable(const std::filesystem::path& policy, int num_last_iterations);

}  // namespace mtac::report
