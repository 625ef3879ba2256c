#pragma once
// Paired comparisons of two policies on the same trials (docs/report.md, "Paired comparisons"):
// trial k of a cell has the same course and start for every policy (eval/trial_plan.h), so the
// two policies' outcomes on trial k form a pair. Reported beside the two completion rates: the
// trials only A finished, only B finished, the exact sign test's p-value, and whether the two
// Wilson intervals are apart.

#include <string>
#include <vector>

#include "report/report_data.h"
#include "report/results_table.h"

namespace mtac::report {

struct PairedComparison {
  const Cell* a = nullptr;
  const Cell* b = nullptr;
  int64_t pairs = 0;   // trial indices both cells ran
  int64_t a_only = 0;  // finished by A, not by B
  int64_t b_only = 0;
  double p_value = 1.0;  // exact two-sided sign test on (a_only, b_only)
  // "A ahead" / "B ahead" when the intervals do not overlap, else "tie (intervals overlap)".
  std::string verdict;
};

// Pairs the trials of cells a and b by trial index. Both cells must be of the same terrain type,
// scale and speed (throws mtac::Error otherwise).
PairedComparison ComparePaired(const Evaluation& e, const Cell& a, const Cell& b);

// For every (terrain type, scale, speed) with cells of both policies, in the order of `cells`:
// `policy_a` against `policy_b` (indices into e.policies). `test_map` selects the test-map cells
// instead of the rows.
std::vector<PairedComparison> ComparePolicies(const Evaluation& e, const std::vector<Cell>& cells,
                                              int policy_a, int policy_b, bool test_map);

// One row per comparison: terrain, difficulty, speed, A, B, both rates, A only, B only, p, verdict.
report::Table PairedTable(const Evaluation& e, const std::vector<PairedComparison>& comparisons);

// The report README's "Paired comparisons" section: the first row policy against each other
// row policy, the first test-map policy against each other one, and the test-map bands that are
// not informative (every policy finished all trials, or every policy none). Empty without pairs.
std::string PairedComparisonSection(const Evaluation& e, const std::vector<Cell>& cells);

}  // namespace mtac::report
