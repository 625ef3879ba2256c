#pragma once
// `mtac report`: turns an evaluation file (schema "mtac.evaluation") into the paper's comparison
// tables (Markdown, LaTeX, CSV; one per terrain type, ordered as the paper's Tables I-III, plus
// the integrated test map), figures (command and joint tracking over one rollout per policy and
// terrain type, completion-rate bars with Wilson intervals, training curves of the policies used)
// and a README.md that shows the tables first and says how everything was produced.
// docs/report.md describes each output.
//
// Every input is read and checked before the first file is written; each file is written to
// PATH.tmp and renamed, the README last.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mtac::stages {

struct ReportOptions {
  std::filesystem::path in;   // artifacts/eval/NAME.h5
  std::filesystem::path out;  // reports/NAME/
  std::filesystem::path paper = "configs/paper_results.yaml";
  std::filesystem::path profiles_dir = "configs/profiles";  // to name each policy's profile
  // A Markdown file of conclusions written for the reader (empty: none): its text becomes the
  // README's "Conclusion" section, before the tables, verbatim.
  std::filesystem::path conclusion;
  // The same sweep's evaluation in MuJoCo (empty: none) and `mtac play` files of the flat walker
  // in both engines: the "Sim-to-sim" section and its tables (report/sim_to_sim.h).
  std::filesystem::path sim_to_sim;
  std::vector<std::filesystem::path> tracking;
};

struct ReportSummary {
  int64_t num_trials = 0;
  int64_t num_cells = 0;
  std::vector<std::filesystem::path> files;  // written, in order (README.md last)
  std::vector<std::string> notes;            // inputs skipped (e.g. a missing policy file)
};

ReportSummary RunReport(const ReportOptions& options);

// For a report that is up to date but for its replay pages (which are not committed: a fresh
// clone has the README, tables and figures but not replays/): writes the replay pages the
// README links that are missing, from the evaluation file, and nothing else, so the committed
// files stay as they are. Returns the pages written.
std::vector<std::filesystem::path> RestoreReplays(const ReportOptions& options);

}  // namespace mtac::stages
