#include "report/paired_comparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.h"
#include "eval/cell_key.h"
#include "eval/sign_test.h"
#include "report/report_text.h"

namespace mtac::report {
namespace {

bool SameCellKey(const Cell& a, const Cell& b) {
  return eval::SameCell(a.terrain_type, a.difficulty_scale, a.velocity_mps, b.terrain_type,
                        b.difficulty_scale, b.velocity_mps);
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

report::Table PairedTable(const Evaluation& e, const std::vector<PairedComparison>& comparisons) {
  report::Table t;
  t.header = {"terrain", "difficulty", "Vel. (m/s)", "A",      "B",        "C.R. A",
              "C.R. B",  "pairs",      "A only",     "B only", "p (sign)", "intervals"};
  using report::Align;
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

std::string PairedComparisonSection(const Evaluation& e, const std::vector<Cell>& cells) {
  std::vector<int> row_policies, map_policies;
  for (const Cell& c : cells) {
    auto& list = c.terrain_type == "test_map" ? map_policies : row_policies;
    if (std::find(list.begin(), list.end(), c.policy) == list.end()) list.push_back(c.policy);
  }
  std::vector<PairedComparison> rows, map;
  for (size_t b = 1; b < row_policies.size(); ++b)
    for (auto& c : ComparePolicies(e, cells, row_policies[0], row_policies[b], false))
      rows.push_back(c);
  for (size_t b = 1; b < map_policies.size(); ++b)
    for (auto& c : ComparePolicies(e, cells, map_policies[0], map_policies[b], true))
      map.push_back(c);
  if (rows.empty() && map.empty()) return "";
  std::ostringstream s;
  s << "## Paired comparisons\n\nEvery policy runs the same trials: trial k of a cell has the "
       "same terrain realization and start for all of them. \"A only\" counts the trials only "
       "A finished, \"B only\" those only B finished; p is the exact two-sided sign test on "
       "these discordant pairs (small p: the difference is unlikely under equal skill). "
       "\"intervals\" says whether the two 95 % Wilson intervals are apart.\n\n";
  if (!rows.empty())
    s << "### Evaluation rows\n\n" << report::ToMarkdown(PairedTable(e, rows)) << "\n";
  if (!map.empty()) s << "### Test map\n\n" << report::ToMarkdown(PairedTable(e, map)) << "\n";
  // Bands (and the held-out courses) where every policy finished all trials, or every policy
  // none: nothing there tells them apart.
  std::vector<std::string> uninformative, informative;
  for (const Cell& c : cells) {
    if (c.terrain_type != "test_map" || c.policy != map_policies[0]) continue;
    bool all_none = true, all_every = true;
    for (const Cell& other : cells)
      if (eval::SameCell(other.terrain_type, other.difficulty_scale, other.velocity_mps,
                         c.terrain_type, c.difficulty_scale, c.velocity_mps)) {
        all_none &= other.successes == 0;
        all_every &= other.successes == other.trials();
      }
    const bool extreme = all_none || all_every;
    (extreme ? uninformative : informative)
        .push_back(BandLabel(c.difficulty_scale) + " at " + Format("%.2f", c.velocity_mps) +
                   " m/s");
  }
  if (!uninformative.empty()) {
    s << "Not informative (every policy finished all trials, or every policy none): ";
    for (size_t i = 0; i < uninformative.size(); ++i) s << (i ? "; " : "") << uninformative[i];
    s << ".\n\n";
  }
  if (!informative.empty()) {
    s << "Informative (the policies differ in what they finished): ";
    for (size_t i = 0; i < informative.size(); ++i) s << (i ? "; " : "") << informative[i];
    s << ".\n\n";
  }
  return s.str();
}

}  // namespace mtac::report
