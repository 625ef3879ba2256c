#include "stages/paired_comparison.h"

#include <cmath>
#include <map>

#include "core/error.h"
#include "eval/sign_test.h"
#include "stages/report_text.h"

namespace mtac::stages {
namespace {

bool SameScale(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::abs(a - b) < 1e-9;
}

bool SameCellKey(const Cell& a, const Cell& b) {
  return a.terrain_type == b.terrain_type && SameScale(a.difficulty_scale, b.difficulty_scale) &&
         std::abs(a.velocity_mps - b.velocity_mps) <= 1e-9;
}

}  // namespace

PairedComparison ComparePaired(const Evaluation& e, const Cell& a, const Cell& b) {
  if (!SameCellKey(a, b))
    throw Error("paired comparison: cells of different terrain, difficulty or speed");
  const EvalTrials& t = e.trials;
  std::map<int32_t, bool> b_success;  // by trial index
  for (size_t row : b.rows) b_success[t.trial[row]] = t.success[row] != 0;
  PairedComparison c;
  c.a = &a;
  c.b = &b;
  for (size_t row : a.rows) {
    const auto it = b_success.find(t.trial[row]);
    if (it == b_success.end()) continue;
    ++c.pairs;
    const bool a_ok = t.success[row] != 0;
    c.a_only += a_ok && !it->second;
    c.b_only += !a_ok && it->second;
  }
  c.p_value = eval::SignTestPValue(c.a_only, c.b_only);
  if (a.interval.lower > b.interval.upper)
    c.verdict = "A ahead";
  else if (b.interval.lower > a.interval.upper)
    c.verdict = "B ahead";
  else
    c.verdict = "tie (intervals overlap)";
  return c;
}

std::vector<PairedComparison> ComparePolicies(const Evaluation& e, const std::vector<Cell>& cells,
                                              int policy_a, int policy_b, bool test_map) {
  std::vector<PairedComparison> out;
  for (const Cell& a : cells) {
    if (a.policy != policy_a || (a.terrain_type == "test_map") != test_map) continue;
    for (const Cell& b : cells)
      if (b.policy == policy_b && SameCellKey(a, b)) out.push_back(ComparePaired(e, a, b));
  }
  return out;
}

eval::Table PairedTable(const Evaluation& e, const std::vector<PairedComparison>& comparisons) {
  eval::Table t;
  t.header = {"terrain", "difficulty", "Vel. (m/s)", "A",      "B",        "C.R. A",
              "C.R. B",  "pairs",      "A only",     "B only", "p (sign)", "intervals"};
  using eval::Align;
  t.align = {Align::kLeft,  Align::kRight, Align::kRight, Align::kLeft,
             Align::kLeft,  Align::kRight, Align::kRight, Align::kRight,
             Align::kRight, Align::kRight, Align::kRight, Align::kLeft};
  for (const PairedComparison& c : comparisons) {
    const Cell& a = *c.a;
    const Cell& b = *c.b;
    const std::string verdict = c.verdict == "A ahead"   ? e.policies[a.policy].label + " ahead"
                                : c.verdict == "B ahead" ? e.policies[b.policy].label + " ahead"
                                                         : c.verdict;
    t.AddRow(
        {a.terrain_type == "test_map" ? "test map" : a.terrain_type,
         std::isnan(a.difficulty_scale) ? "held-out" : Percent(a.difficulty_scale),
         Format("%.2f", a.velocity_mps), e.policies[a.policy].label, e.policies[b.policy].label,
         std::to_string(a.successes) + " / " + std::to_string(a.trials()),
         std::to_string(b.successes) + " / " + std::to_string(b.trials()), std::to_string(c.pairs),
         std::to_string(c.a_only), std::to_string(c.b_only), Format("%.3g", c.p_value), verdict});
  }
  return t;
}

}  // namespace mtac::stages
