#pragma once
// The report's README.md: the tables first, the paired comparisons, the figures, the training
// curves and curriculum outcomes, and how everything was produced (docs/report.md).

#include <filesystem>
#include <string>
#include <vector>

#include "eval/paper_results.h"
#include "report/replay_plan.h"
#include "report/report_data.h"
#include "report/report_inputs.h"
#include "report/terrain_tables.h"
#include "report/tracking_figures.h"

namespace mtac::report {

// The files the README names: the evaluation file, the report folder, the paper's values and
// the profiles folder policies were matched against.
struct ReadmeSources {
  std::filesystem::path in, out, paper, profiles_dir;
  std::filesystem::path conclusion_file;  // empty: no "Conclusion" section
  std::string conclusion;                 // its Markdown
  // The sim-to-sim section (sim_to_sim.h), empty for none, and the files it was made from.
  std::string sim_to_sim;
  std::filesystem::path sim_to_sim_file;
  std::vector<std::filesystem::path> tracking_files;
};

std::string ReportReadme(const ReadmeSources& options, const Evaluation& e,
                         const std::vector<Cell>& cells, const std::vector<TerrainReport>& reports,
                         const std::vector<TrackingFigure>& figures, const ReplayPlan& replays,
                         const ReportInputs& inputs, bool have_training_curves,
                         const eval::PaperResults& paper);

}  // namespace mtac::report
