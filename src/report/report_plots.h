#pragma once
// The figures of `mtac report` (gnuplot PNG, written atomically by RenderPng): command tracking and
// joint tracking over one evaluation rollout, and completion-rate bar charts with Wilson intervals.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "report/report_data.h"

namespace mtac::report {

// Commanded versus measured v_x, v_y (base frame) and yaw rate, and position versus PD target of
// the three joints of the left-front leg (the joints named LF_*, else the first three), over the
// rollout of trial `row`: a 2 x 3 grid.
void WriteTrackingPlot(const Evaluation& evaluation, size_t row, const std::string& title,
                       const std::filesystem::path& png);

// Position versus PD target of every joint over the rollout of trial `row`, one panel per joint
// (rows of three: one leg per row for the 12 joints of ANYmal).
void WriteJointGridPlot(const Evaluation& evaluation, size_t row, const std::string& title,
                        const std::filesystem::path& png);

// One bar of a completion chart: series `series` (a policy) in group `group` (a cell).
struct CompletionBar {
  size_t group = 0;
  size_t series = 0;
  double rate = 0.0;   // in [0, 1]
  double lower = 0.0;  // Wilson interval
  double upper = 0.0;
  double paper = 0.0;  // the paper's value, NaN when it reports none
};

// Grouped bars of completion rate (%) with the Wilson intervals as error bars and the paper's
// values as markers.
void WriteCompletionChart(const std::string& title, const std::vector<std::string>& groups,
                          const std::vector<std::string>& series,
                          const std::vector<CompletionBar>& bars, const std::filesystem::path& png);

}  // namespace mtac::report
