#pragma once
// The report's tracking figures: one representative rollout per policy and terrain type (the
// first trial at the largest difficulty run, the lowest commanded velocity), its file names and
// caption.

#include <cstddef>
#include <string>
#include <vector>

#include "eval/paper_results.h"
#include "report/report_data.h"

namespace mtac::report {

struct TrackingFigure {
  std::string heading;
  std::string tracking_png;
  std::string joints_png;
  size_t row = 0;
  std::string title;
};

// The figures for `terrains` (report order), policies in the paper's row order.
std::vector<TrackingFigure> PlanTrackingFigures(const Evaluation& e,
                                                const std::vector<std::string>& terrains,
                                                const eval::PaperResults& paper);
}  // namespace mtac::report
