#include "report/terrain_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "eval/cell_key.h"
#include "eval/trial_plan.h"
#include "report/report_text.h"

namespace mtac::report {
namespace {

std::string TableCaption(const std::string& type) {
  static const char* kNumerals[] = {"", "I", "II", "III"};
  const int table = eval::PaperTableOf(type);
  if (type == eval::kTestMapType)
    return "Integrated test map: success, time to goal, tracking, experts";
  const std::string what = type == "stairs"  ? "Stair pyramid"
                           : type == "bumpy" ? "Bumpy terrain"
                           : type == "steps" ? "Stepped terrain"
                                             : "Terrain '" + type + "'";
  return what + " completion rates" +
         (table ? std::string(" (the paper's Table ") + kNumerals[table] + ")" : std::string());
}

std::string GroupLabel(double scale, double velocity) {
  return (std::isnan(scale) ? std::string() : Percent(scale) + ", ") + Format("%.2f", velocity) +
         " m/s";
}

// Share of the samples on each terrain family during which each expert drove the legs.
std::string ExpertShares(const Evaluation& e, const Cell& c, int family) {
  const EvalRollouts& r = e.rollouts;
  std::vector<int64_t> counts(r.expert_names.size(), 0);
  int64_t on_family = 0;
  bool has_experts = false;
  for (size_t row : c.rows) {
    const size_t first = static_cast<size_t>(e.trials.rollout_offset[row]);
    const size_t last = first + static_cast<size_t>(e.trials.rollout_length[row]);
    for (size_t k = first; k < last; ++k) {
      if (r.active_expert[k] >= 0) has_experts = true;
      if (r.terrain_family[k] != family) continue;
      ++on_family;
      if (r.active_expert[k] >= 0) ++counts[static_cast<size_t>(r.active_expert[k])];
    }
  }
  if (!has_experts) return "-";
  if (on_family == 0) return "not visited";
  std::string text;
  for (size_t x = 0; x < counts.size(); ++x)
    text += (x ? ", " : "") + r.expert_names[x] + " " +
            Percent(static_cast<double>(counts[x]) / static_cast<double>(on_family));
  return text;
}

}  // namespace

std::string TerrainTitle(const std::string& type) {
  if (type == "stairs") return "Stairs";
  if (type == "bumpy") return "Bumpy";
  if (type == "steps") return "Stepped";
  if (type == eval::kTestMapType) return "Test map";
  return type;
}

// Terrain types in report order: the paper's tables, then others as they appear, the test map
// last.
std::vector<std::string> TerrainOrder(const std::vector<Cell>& cells) {
  std::vector<std::string> order;
  for (const char* type : {"stairs", "bumpy", "steps"})
    for (const Cell& c : cells)
      if (c.terrain_type == type) {
        order.push_back(type);
        break;
      }
  for (const Cell& c : cells)
    if (c.terrain_type != eval::kTestMapType &&
        std::find(order.begin(), order.end(), c.terrain_type) == order.end())
      order.push_back(c.terrain_type);
  for (const Cell& c : cells)
    if (c.terrain_type == eval::kTestMapType) {
      order.push_back(eval::kTestMapType);
      break;
    }
  return order;
}

// Row order of a policy: the paper's labels in the paper's order (MTAC, then Generalized PPO),
// then the others by their index in /policies.
int PolicyRank(const eval::PaperResults& paper, const std::string& label, int index) {
  std::vector<std::string> labels;
  for (const auto& r : paper.results)
    if (std::find(labels.begin(), labels.end(), r.policy_label) == labels.end())
      labels.push_back(r.policy_label);
  const auto it = std::find(labels.begin(), labels.end(), label);
  return it != labels.end() ? static_cast<int>(it - labels.begin()) : 1000 + index;
}

TerrainReport TerrainTable(const Evaluation& e, const std::vector<Cell>& cells,
                           const eval::PaperResults& paper, const std::string& type) {
  TerrainReport report;
  report.type = type;
  Table& t = report.table;
  t.caption = TableCaption(type);
  t.label = "tab:" + Slug(type);
  t.header = {"Policy", "Terr. Type",  "Terr. Difficulty", "Vel. (m/s)",         "C.R.",
              "95% CI", "n",           "C.R. (paper)",     "time to finish (s)", "falls",
              "stuck",  "left course", "distance (m)"};
  t.align.assign(t.header.size(), Align::kRight);
  t.align[0] = t.align[1] = Align::kLeft;
  struct Row {
    double velocity, scale;
    int rank;
    const Cell* cell;  // null: a paper row we did not run
    std::string label;
    std::optional<eval::PaperResult> reported;
  };
  std::vector<Row> rows;
  for (const Cell& c : cells) {
    if (c.terrain_type != type) continue;
    const EvalPolicy& p = e.policies[static_cast<size_t>(c.policy)];
    rows.push_back(
        {c.velocity_mps, c.difficulty_scale, PolicyRank(paper, p.label, c.policy), &c, p.label,
         eval::FindPaperResult(paper, p.label, type, c.difficulty_scale, c.velocity_mps)});
  }
  for (const auto& r : paper.results) {
    if (r.terrain_type != type) continue;
    const bool run = std::any_of(rows.begin(), rows.end(), [&](const Row& row) {
      return row.cell && row.label == r.policy_label &&
             eval::SameDifficultyScale(row.scale, r.difficulty_scale) &&
             eval::SameSpeed(row.velocity, r.velocity_mps);
    });
    if (!run)
      rows.push_back({r.velocity_mps, r.difficulty_scale, PolicyRank(paper, r.policy_label, 0),
                      nullptr, r.policy_label, r});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.velocity != b.velocity) return a.velocity < b.velocity;
    if (a.scale != b.scale) return a.scale < b.scale;
    return a.rank < b.rank;
  });
  std::map<int, size_t> series_of_rank;
  std::vector<std::pair<int, std::string>> ranked;
  for (const Row& row : rows)
    if (row.cell && !series_of_rank.count(row.rank)) {
      series_of_rank[row.rank] = 0;
      ranked.push_back({row.rank, row.label});
    }
  std::sort(ranked.begin(), ranked.end());
  for (size_t k = 0; k < ranked.size(); ++k) {
    series_of_rank[ranked[k].first] = k;
    report.series.push_back(ranked[k].second);
  }
  for (const Row& row : rows) {
    const std::string reported =
        row.reported ? Percent(row.reported->completion_rate) : "not reported";
    const std::string difficulty = std::isnan(row.scale) ? "-" : Percent(row.scale);
    if (!row.cell) {
      t.AddRow({row.label, TerrainTitle(type), difficulty, Format("%.2f", row.velocity), "not run",
                "-", "0", reported, "-", "-", "-", "-", "-"});
      continue;
    }
    const Cell& c = *row.cell;
    t.AddRow({row.label, TerrainTitle(type), difficulty, Format("%.2f", row.velocity),
              Percent(c.completion_rate()), IntervalText(c.interval), std::to_string(c.trials()),
              reported, Format("%.1f", c.mean_time_to_finish_s), std::to_string(c.falls),
              std::to_string(c.stuck), std::to_string(c.left_course),
              Format("%.2f", c.mean_distance_m)});
    const std::string group = GroupLabel(row.scale, row.velocity);
    auto g = std::find(report.groups.begin(), report.groups.end(), group);
    if (g == report.groups.end()) g = report.groups.insert(report.groups.end(), group);
    report.bars.push_back(
        {static_cast<size_t>(g - report.groups.begin()), series_of_rank[row.rank],
         c.completion_rate(), c.interval.lower, c.interval.upper,
         row.reported ? row.reported->completion_rate : std::numeric_limits<double>::quiet_NaN()});
  }
  return report;
}

TerrainReport TestMapTable(const Evaluation& e, const std::vector<Cell>& cells,
                           const eval::PaperResults& paper) {
  TerrainReport report;
  report.type = eval::kTestMapType;
  Table& t = report.table;
  t.caption = TableCaption(eval::kTestMapType);
  t.label = "tab:test_map";
  t.header = {"Policy",
              "courses",
              "Vel. (m/s)",
              "success rate",
              "95% CI",
              "n",
              "time to goal (s)",
              "mean |v_x error| (m/s)",
              "mean |yaw rate error| (rad/s)",
              "falls",
              "stuck",
              "distance (m)"};
  t.align.assign(t.header.size(), Align::kRight);
  t.align[0] = t.align[1] = Align::kLeft;
  const auto& families = e.rollouts.terrain_family_names;
  for (const auto& family : families) {
    t.header.push_back("experts on " + family);
    t.align.push_back(Align::kLeft);
  }
  t.header.push_back("paper");
  t.align.push_back(Align::kLeft);
  std::vector<const Cell*> rows;
  for (const Cell& c : cells)
    if (c.terrain_type == eval::kTestMapType) rows.push_back(&c);
  // Held-out courses first, then the bands by difficulty; within each, by speed, then policy.
  const auto band_rank = [](const Cell* c) {
    return std::isnan(c->difficulty_scale) ? -1.0 : c->difficulty_scale;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const Cell* a, const Cell* b) {
    if (band_rank(a) != band_rank(b)) return band_rank(a) < band_rank(b);
    if (a->velocity_mps != b->velocity_mps) return a->velocity_mps < b->velocity_mps;
    return PolicyRank(paper, e.policies[static_cast<size_t>(a->policy)].label, a->policy) <
           PolicyRank(paper, e.policies[static_cast<size_t>(b->policy)].label, b->policy);
  });
  for (const Cell* c : rows) {
    const EvalPolicy& p = e.policies[static_cast<size_t>(c->policy)];
    std::vector<std::string> cellsText = {p.label,
                                          BandLabel(c->difficulty_scale),
                                          Format("%.2f", c->velocity_mps),
                                          Percent(c->completion_rate()),
                                          IntervalText(c->interval),
                                          std::to_string(c->trials()),
                                          Format("%.1f", c->mean_time_to_finish_s),
                                          Format("%.3f", c->mean_abs_vx_error_mps),
                                          Format("%.3f", c->mean_abs_yaw_rate_error_rad_per_s),
                                          std::to_string(c->falls),
                                          std::to_string(c->stuck),
                                          Format("%.2f", c->mean_distance_m)};
    for (size_t f = 0; f < families.size(); ++f)
      cellsText.push_back(ExpertShares(e, *c, static_cast<int>(f)));
    cellsText.push_back("not reported");
    t.AddRow(std::move(cellsText));
    const std::string group =
        BandLabel(c->difficulty_scale) + ", " + Format("%.2f", c->velocity_mps) + " m/s";
    auto g = std::find(report.groups.begin(), report.groups.end(), group);
    if (g == report.groups.end()) g = report.groups.insert(report.groups.end(), group);
    auto s = std::find(report.series.begin(), report.series.end(), p.label);
    if (s == report.series.end()) s = report.series.insert(report.series.end(), p.label);
    report.bars.push_back({static_cast<size_t>(g - report.groups.begin()),
                           static_cast<size_t>(s - report.series.begin()), c->completion_rate(),
                           c->interval.lower, c->interval.upper,
                           std::numeric_limits<double>::quiet_NaN()});
  }
  return report;
}

// Every cell with its raw numbers, for scripts.
Table RawCells(const Evaluation& e, const std::vector<Cell>& cells,
               const eval::PaperResults& paper) {
  Table t;
  t.header = {"policy",
              "label",
              "terrain_type",
              "difficulty_scale",
              "velocity_mps",
              "trials",
              "successes",
              "completion_rate",
              "wilson_lower",
              "wilson_upper",
              "paper_completion_rate",
              "falls",
              "stuck",
              "left_course",
              "mean_time_to_finish_s",
              "mean_distance_m",
              "mean_abs_vx_error_mps",
              "mean_abs_yaw_rate_error_rad_per_s"};
  for (const Cell& c : cells) {
    const EvalPolicy& p = e.policies[static_cast<size_t>(c.policy)];
    const auto reported =
        eval::FindPaperResult(paper, p.label, c.terrain_type, c.difficulty_scale, c.velocity_mps);
    t.AddRow({p.name, p.label, c.terrain_type, CsvNumber(c.difficulty_scale),
              CsvNumber(c.velocity_mps), std::to_string(c.trials()), std::to_string(c.successes),
              CsvNumber(c.completion_rate()), CsvNumber(c.interval.lower),
              CsvNumber(c.interval.upper), reported ? CsvNumber(reported->completion_rate) : "",
              std::to_string(c.falls), std::to_string(c.stuck), std::to_string(c.left_course),
              CsvNumber(c.mean_time_to_finish_s), CsvNumber(c.mean_distance_m),
              CsvNumber(c.mean_abs_vx_error_mps), CsvNumber(c.mean_abs_yaw_rate_error_rad_per_s)});
  }
  return t;
}

}  // namespace mtac::report
