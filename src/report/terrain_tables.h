#pragma once
// The report's comparison tables, one per terrain type (stairs, bumpy, steps as the paper's
// Tables I-III, then other types, the integrated test map last), each with the completion-chart
// bars drawn from it, and the raw per-cell table for scripts (docs/report.md).

#include <string>
#include <vector>

#include "eval/paper_results.h"
#include "report/report_data.h"
#include "report/report_plots.h"
#include "report/results_table.h"

namespace mtac::report {

// One terrain type's table and completion chart.
struct TerrainReport {
  std::string type;
  Table table;
  std::vector<std::string> groups;  // completion chart groups
  std::vector<std::string> series;  // policy labels
  std::vector<CompletionBar> bars;
};

// "Stairs", "Bumpy", "Stepped", "Test map", else the type itself.
std::string TerrainTitle(const std::string& type);

// Terrain types in report order: the paper's tables, then others as they appear, the test map
// last.
std::vector<std::string> TerrainOrder(const std::vector<Cell>& cells);

// Row order of a policy: the paper's labels in the paper's order (MTAC, then Generalized PPO),
// then the others by their index in /policies.
int PolicyRank(const eval::PaperResults& paper, const std::string& label, int index);

// The table of one terrain type of the rows, with the paper's value beside each cell and the
// paper's rows we did not run.
TerrainReport TerrainTable(const Evaluation& e, const std::vector<Cell>& cells,
                           const eval::PaperResults& paper, const std::string& type);

// The integrated test map's table: held-out courses, then the bands, with each expert's share of
// the time per terrain family.
TerrainReport TestMapTable(const Evaluation& e, const std::vector<Cell>& cells,
                           const eval::PaperResults& paper);

// Every cell with its raw numbers, for scripts (completion_rates.csv).
Table RawCells(const Evaluation& e, const std::vector<Cell>& cells,
               const eval::PaperResults& paper);

}  // namespace mtac::report
