#include "stages/report_stage.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/config.h"
#include "core/config_recipe.h"
#include "core/error.h"
#include "eval/paper_results.h"
#include "hrl/high_policy_file.h"
#include "policy/policy_file.h"
#include "policy/train_expert_config.h"
#include "report/curriculum_table.h"
#include "report/high_level_training_plots.h"
#include "report/paired_comparison.h"
#include "report/report_data.h"
#include "report/report_plots.h"
#include "report/report_text.h"
#include "report/results_table.h"
#include "report/training_plots.h"

namespace mtac::stages {
namespace {

constexpr char kTestMap[] = "test_map";
constexpr int kCurriculumTableIterations = 50;  // the curriculum table sums these last iterations

std::string TerrainTitle(const std::string& type) {
  if (type == "stairs") return "Stairs";
  if (type == "bumpy") return "Bumpy";
  if (type == "steps") return "Stepped";
  if (type == kTestMap) return "Test map";
  return type;
}

std::string TableCaption(const std::string& type) {
  static const char* kNumerals[] = {"", "I", "II", "III"};
  const int table = eval::PaperTableOf(type);
  if (type == kTestMap) return "Integrated test map: success, time to goal, tracking, experts";
  const std::string what = type == "stairs"  ? "Stair pyramid"
                           : type == "bumpy" ? "Bumpy terrain"
                           : type == "steps" ? "Stepped terrain"
                                             : "Terrain '" + type + "'";
  return what + " completion rates" +
         (table ? std::string(" (the paper's Table ") + kNumerals[table] + ")" : std::string());
}

// Terrain types in report order: the paper's tables, then others as they appear, the test map
// last.
std::vector<std::string> TerrainOrder(const std::vector<report::Cell>& cells) {
  std::vector<std::string> order;
  for (const char* type : {"stairs", "bumpy", "steps"})
    for (const report::Cell& c : cells)
      if (c.terrain_type == type) {
        order.push_back(type);
        break;
      }
  for (const report::Cell& c : cells)
    if (c.terrain_type != kTestMap &&
        std::find(order.begin(), order.end(), c.terrain_type) == order.end())
      order.push_back(c.terrain_type);
  for (const report::Cell& c : cells)
    if (c.terrain_type == kTestMap) {
      order.push_back(kTestMap);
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

// ---------------------------------------------------------------------------------------------
// Policy files: what trained them.

struct PolicyFileInfo {
  std::string path;
  std::string used_by;  // "expert (stairs, bumpy)"
  std::string name;
  std::string profile;
  int64_t num_envs = 0;
  int64_t max_iterations = 0;
  int64_t iteration = 0;
  uint64_t seed = 0;
  std::string git_commit;
  std::string created_utc;
};

struct Inputs {
  std::vector<PolicyFileInfo> policies;        // schema mtac.policy: training curves drawn
  std::vector<PolicyFileInfo> others;          // other policy files the trials used (no curves)
  std::vector<std::string> terrains;           // schema mtac.terrain
  std::vector<std::string> notes;              // files skipped, and why
  std::vector<std::string> high_level_curves;  // PNGs of the high-level policies' training logs
  // Per-level curriculum outcomes at the end of training, one per policy that logged them.
  std::vector<std::pair<std::string, report::Table>> curriculum_tables;
};

int64_t YamlInt(const YAML::Node& root, const char* section, const char* key, int64_t fallback) {
  const YAML::Node node = root[section] ? root[section][key] : YAML::Node();
  int64_t value = fallback;
  if (node && node.IsScalar()) config::detail::ParseInt64(node.Scalar(), value);
  return value;
}

// The profile in `profiles_dir` whose train_expert budget (robots, iterations) matches.
std::string MatchProfile(const std::filesystem::path& profiles_dir, int64_t num_envs,
                         int64_t max_iterations) {
  const policy::TrainExpertConfig defaults;
  std::error_code ec;
  if (!std::filesystem::is_directory(profiles_dir, ec)) return "not recorded";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(profiles_dir, ec))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    try {
      const YAML::Node section = YAML::LoadFile(file.string())["train_expert"];
      if (!section || !section.IsMap()) continue;
      if (YamlInt(section, "env", "num_envs", defaults.env.num_envs) == num_envs &&
          YamlInt(section, "train", "max_iterations", defaults.train.max_iterations) ==
              max_iterations)
        return file.stem().string() + " (by budget)";
    } catch (const YAML::Exception&) {
    }
  }
  return "custom";
}

Inputs ReadInputs(const report::Evaluation& e, const std::filesystem::path& profiles_dir) {
  std::vector<std::string> paths = e.provenance.input_paths;
  for (const auto& file : e.trials.policy_file)
    if (std::find(paths.begin(), paths.end(), file) == paths.end()) paths.push_back(file);
  Inputs inputs;
  for (const auto& path : paths) {
    // Which evaluated policies used the file, on which terrain types.
    std::map<std::string, std::set<std::string>> users;
    for (size_t i = 0; i < e.trials.size(); ++i)
      if (e.trials.policy_file[i] == path)
        users[e.policies[static_cast<size_t>(e.trials.policy[i])].name].insert(
            e.trials.terrain_type[i]);
    std::string used_by;
    for (const auto& [name, types] : users) {
      used_by += (used_by.empty() ? "" : "; ") + name + " (";
      bool first = true;
      for (const auto& type : types) {
        used_by += (first ? "" : ", ") + type;
        first = false;
      }
      used_by += ")";
    }
    if (!std::filesystem::exists(path)) {
      inputs.notes.push_back("`" + path + "`: file missing, no training curves");
      continue;
    }
    try {
      const h5::Reader r(path);
      const std::string schema =
          r.HasAttribute("/", "schema") ? r.GetStringAttribute("/", "schema") : "";
      if (schema == "mtac.terrain" && used_by.empty()) {
        inputs.terrains.push_back(path);
        continue;
      }
      const bool low_level = schema == policy::kPolicySchema;
      if (!low_level && (used_by.empty() || !r.HasAttribute("/", "config_yaml"))) {
        inputs.notes.push_back("`" + path + "`: schema '" + schema + "', not " +
                               policy::kPolicySchema + ": no training curves");
        continue;
      }
      // A low-level policy, or another policy artifact the trials used (the high-level MTAC
      // controller): its provenance goes into the table either way.
      PolicyFileInfo info;
      info.path = path;
      info.used_by = used_by.empty() ? "-" : used_by;
      const Provenance p = ReadProvenance(r);
      info.name = r.HasAttribute("/", "name") ? r.GetStringAttribute("/", "name") : "";
      const YAML::Node config = YAML::Load(p.config_yaml);
      const policy::TrainExpertConfig defaults;
      info.num_envs = YamlInt(config, "env", "num_envs", low_level ? defaults.env.num_envs : 0);
      info.max_iterations =
          YamlInt(config, "train", "max_iterations", low_level ? defaults.train.max_iterations : 0);
      info.iteration =
          r.Has("/progress/iteration") ? r.ReadScalar<int64_t>("/progress/iteration") : -1;
      info.seed = p.seed;
      info.git_commit = p.git_commit + (p.git_dirty ? " (dirty)" : "");
      info.created_utc = p.created_utc;
      if (const auto recipe = ReadConfigRecipe(r))
        info.profile = DescribeConfigRecipe(*recipe);
      else  // written before recipes were recorded
        info.profile =
            low_level ? MatchProfile(profiles_dir, info.num_envs, info.max_iterations) : "-";
      if (!low_level) {
        inputs.others.push_back(info);
        if (schema != hrl::kHighPolicySchema)  // high-level policies get curves of their own
          inputs.notes.push_back("`" + path + "`: schema '" + schema + "', not " +
                                 policy::kPolicySchema + ": no training curves");
        continue;
      }
      if (!r.Has("/log/iteration")) {
        inputs.others.push_back(info);
        inputs.notes.push_back("`" + path + "`: no training log, no training curves");
        continue;
      }
      inputs.policies.push_back(info);
    } catch (const Error& error) {
      inputs.notes.push_back("`" + path + "`: unreadable (" + error.what() +
                             "), no training curves");
    } catch (const YAML::Exception& error) {
      inputs.notes.push_back("`" + path + "`: config_yaml unreadable (" + error.msg + ")");
    }
  }
  return inputs;
}

// ---------------------------------------------------------------------------------------------
// Tables

struct TerrainReport {
  std::string type;
  report::Table table;
  std::vector<std::string> groups;  // completion chart groups
  std::vector<std::string> series;  // policy labels
  std::vector<report::CompletionBar> bars;
};

std::string GroupLabel(double scale, double velocity) {
  return (std::isnan(scale) ? std::string() : report::Percent(scale) + ", ") +
         report::Format("%.2f", velocity) + " m/s";
}

TerrainReport TerrainTable(const report::Evaluation& e, const std::vector<report::Cell>& cells,
                           const eval::PaperResults& paper, const std::string& type) {
  TerrainReport report;
  report.type = type;
  report::Table& t = report.table;
  t.caption = TableCaption(type);
  t.label = "tab:" + report::Slug(type);
  t.header = {"Policy", "Terr. Type",  "Terr. Difficulty", "Vel. (m/s)",         "C.R.",
              "95% CI", "n",           "C.R. (paper)",     "time to finish (s)", "falls",
              "stuck",  "left course", "distance (m)"};
  using report::Align;
  t.align.assign(t.header.size(), Align::kRight);
  t.align[0] = t.align[1] = Align::kLeft;
  struct Row {
    double velocity, scale;
    int rank;
    const report::Cell* cell;  // null: a paper row we did not run
    std::string label;
    std::optional<eval::PaperResult> reported;
  };
  std::vector<Row> rows;
  for (const report::Cell& c : cells) {
    if (c.terrain_type != type) continue;
    const report::EvalPolicy& p = e.policies[static_cast<size_t>(c.policy)];
    rows.push_back(
        {c.velocity_mps, c.difficulty_scale, PolicyRank(paper, p.label, c.policy), &c, p.label,
         eval::FindPaperResult(paper, p.label, type, c.difficulty_scale, c.velocity_mps)});
  }
  for (const auto& r : paper.results) {
    if (r.terrain_type != type) continue;
    const bool run = std::any_of(rows.begin(), rows.end(), [&](const Row& row) {
      return row.cell && row.label == r.policy_label &&
             std::abs(row.scale - r.difficulty_scale) < 1e-6 &&
             std::abs(row.velocity - r.velocity_mps) < 1e-6;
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
        row.reported ? report::Percent(row.reported->completion_rate) : "not reported";
    const std::string difficulty = std::isnan(row.scale) ? "-" : report::Percent(row.scale);
    if (!row.cell) {
      t.AddRow({row.label, TerrainTitle(type), difficulty, report::Format("%.2f", row.velocity),
                "not run", "-", "0", reported, "-", "-", "-", "-", "-"});
      continue;
    }
    const report::Cell& c = *row.cell;
    t.AddRow({row.label, TerrainTitle(type), difficulty, report::Format("%.2f", row.velocity),
              report::Percent(c.completion_rate()), report::IntervalText(c.interval),
              std::to_string(c.trials()), reported, report::Format("%.1f", c.mean_time_to_finish_s),
              std::to_string(c.falls), std::to_string(c.stuck), std::to_string(c.left_course),
              report::Format("%.2f", c.mean_distance_m)});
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

// Share of the samples on each terrain family during which each expert drove the legs.
std::string ExpertShares(const report::Evaluation& e, const report::Cell& c, int family) {
  const report::EvalRollouts& r = e.rollouts;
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
            report::Percent(static_cast<double>(counts[x]) / static_cast<double>(on_family));
  return text;
}

TerrainReport TestMapTable(const report::Evaluation& e, const std::vector<report::Cell>& cells,
                           const eval::PaperResults& paper) {
  TerrainReport report;
  report.type = kTestMap;
  report::Table& t = report.table;
  t.caption = TableCaption(kTestMap);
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
  using report::Align;
  t.align.assign(t.header.size(), Align::kRight);
  t.align[0] = t.align[1] = Align::kLeft;
  const auto& families = e.rollouts.terrain_family_names;
  for (const auto& family : families) {
    t.header.push_back("experts on " + family);
    t.align.push_back(Align::kLeft);
  }
  t.header.push_back("paper");
  t.align.push_back(Align::kLeft);
  std::vector<const report::Cell*> rows;
  for (const report::Cell& c : cells)
    if (c.terrain_type == kTestMap) rows.push_back(&c);
  // Held-out courses first, then the bands by difficulty; within each, by speed, then policy.
  const auto band_rank = [](const report::Cell* c) {
    return std::isnan(c->difficulty_scale) ? -1.0 : c->difficulty_scale;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const report::Cell* a, const report::Cell* b) {
    if (band_rank(a) != band_rank(b)) return band_rank(a) < band_rank(b);
    if (a->velocity_mps != b->velocity_mps) return a->velocity_mps < b->velocity_mps;
    return PolicyRank(paper, e.policies[static_cast<size_t>(a->policy)].label, a->policy) <
           PolicyRank(paper, e.policies[static_cast<size_t>(b->policy)].label, b->policy);
  });
  for (const report::Cell* c : rows) {
    const report::EvalPolicy& p = e.policies[static_cast<size_t>(c->policy)];
    std::vector<std::string> cellsText = {
        p.label,
        report::BandLabel(c->difficulty_scale),
        report::Format("%.2f", c->velocity_mps),
        report::Percent(c->completion_rate()),
        report::IntervalText(c->interval),
        std::to_string(c->trials()),
        report::Format("%.1f", c->mean_time_to_finish_s),
        report::Format("%.3f", c->mean_abs_vx_error_mps),
        report::Format("%.3f", c->mean_abs_yaw_rate_error_rad_per_s),
        std::to_string(c->falls),
        std::to_string(c->stuck),
        report::Format("%.2f", c->mean_distance_m)};
    for (size_t f = 0; f < families.size(); ++f)
      cellsText.push_back(ExpertShares(e, *c, static_cast<int>(f)));
    cellsText.push_back("not reported");
    t.AddRow(std::move(cellsText));
    const std::string group = report::BandLabel(c->difficulty_scale) + ", " +
                              report::Format("%.2f", c->velocity_mps) + " m/s";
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
report::Table RawCells(const report::Evaluation& e, const std::vector<report::Cell>& cells,
                       const eval::PaperResults& paper) {
  report::Table t;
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
  for (const report::Cell& c : cells) {
    const report::EvalPolicy& p = e.policies[static_cast<size_t>(c.policy)];
    const auto reported =
        eval::FindPaperResult(paper, p.label, c.terrain_type, c.difficulty_scale, c.velocity_mps);
    t.AddRow({p.name, p.label, c.terrain_type, report::CsvNumber(c.difficulty_scale),
              report::CsvNumber(c.velocity_mps), std::to_string(c.trials()),
              std::to_string(c.successes), report::CsvNumber(c.completion_rate()),
              report::CsvNumber(c.interval.lower), report::CsvNumber(c.interval.upper),
              reported ? report::CsvNumber(reported->completion_rate) : "", std::to_string(c.falls),
              std::to_string(c.stuck), std::to_string(c.left_course),
              report::CsvNumber(c.mean_time_to_finish_s), report::CsvNumber(c.mean_distance_m),
              report::CsvNumber(c.mean_abs_vx_error_mps),
              report::CsvNumber(c.mean_abs_yaw_rate_error_rad_per_s)});
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// Figures

struct TrackingFigure {
  std::string heading;
  std::string tracking_png;
  std::string joints_png;
  size_t row = 0;
  std::string title;
};

std::vector<TrackingFigure> PlanTrackingFigures(const report::Evaluation& e,
                                                const std::vector<std::string>& terrains,
                                                const eval::PaperResults& paper) {
  std::vector<int> order(e.policies.size());
  for (size_t p = 0; p < order.size(); ++p) order[p] = static_cast<int>(p);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return PolicyRank(paper, e.policies[static_cast<size_t>(a)].label, a) <
           PolicyRank(paper, e.policies[static_cast<size_t>(b)].label, b);
  });
  std::vector<TrackingFigure> figures;
  for (const auto& type : terrains)
    for (int p : order) {
      const int64_t row = report::RepresentativeTrial(e, p, type);
      if (row < 0) continue;
      const size_t i = static_cast<size_t>(row);
      const report::EvalPolicy& policy = e.policies[static_cast<size_t>(p)];
      const report::EvalTrials& t = e.trials;
      TrackingFigure f;
      f.row = i;
      const std::string slug = report::Slug(policy.name) + "_" + report::Slug(type);
      f.tracking_png = "tracking_" + slug + ".png";
      f.joints_png = "joints_" + slug + ".png";
      f.heading = policy.label + " (" + policy.name + ") on " + TerrainTitle(type);
      f.title = f.heading + ": " +
                (std::isnan(t.difficulty_scale[i])
                     ? std::string()
                     : "difficulty " + report::Percent(t.difficulty_scale[i]) + ", ") +
                report::Format("%.2f", t.velocity_mps[i]) + " m/s, trial " +
                std::to_string(t.trial[i]) + ", course " + t.course_name[i] + ": " + t.outcome[i];
      figures.push_back(f);
    }
  return figures;
}

// ---------------------------------------------------------------------------------------------
// README

std::string Code(const std::string& text) { return "`" + text + "`"; }

std::string Readme(const ReportOptions& options, const report::Evaluation& e,
                   const std::vector<report::Cell>& cells,
                   const std::vector<TerrainReport>& reports,
                   const std::vector<TrackingFigure>& figures, const Inputs& inputs,
                   bool have_training_curves, const eval::PaperResults& paper) {
  const Provenance& p = e.provenance;
  std::ostringstream s;
  std::string names;
  for (size_t i = 0; i < e.policies.size(); ++i)
    names += (i ? ", " : "") + e.policies[i].name + " (\"" + e.policies[i].label + "\")";
  s << "# Evaluation report: " << e.name << "\n\n"
    << e.trials.size() << " trials in " << cells.size() << " cells of " << e.policies.size()
    << " policies (" << names << ") from " << Code(options.in.string()) << ", written by `mtac "
    << p.stage << "` at git " << Code(p.git_commit) << (p.git_dirty ? " (dirty)" : "") << " on "
    << p.created_utc << ".\n\n"
    << "C.R. is the completion rate, successes / trials, with its 95 % Wilson score interval and "
       "the number of trials n; \"C.R. (paper)\" is the value the paper reports for the same "
       "policy, terrain, difficulty and velocity ("
    << Code(options.paper.string())
    << "). Time to finish is the mean over successful trials; falls count the trials that ended "
       "in a fall; distance is the mean forward progress from the start line.\n\n"
    << "## Tables\n\n";
  for (const auto& r : reports) {
    s << "### " << r.table.caption << "\n\n" << report::ToMarkdown(r.table) << "\n";
    if (r.type == kTestMap)
      s << "The paper reports no numbers for the test map (\"not reported\"). \"experts on F\" "
           "is, for a policy with experts, the share of the time on terrain family F during which "
           "each expert drove the legs.\n\n";
    const std::string stem = "table_" + report::Slug(r.type);
    s << "Also as [CSV](" << stem << ".csv) and [LaTeX](" << stem << ".tex).\n\n";
  }
  s << report::PairedComparisonSection(e, cells);
  s << "Every cell with its raw numbers: [completion_rates.csv](completion_rates.csv).\n\n"
    << "## Figures\n\n### Completion rates\n\nBars: our completion rate; error bars: 95 % "
       "Wilson interval; diamonds: the paper's value.\n\n";
  for (const auto& r : reports)
    s << "![" << r.table.caption << "](completion_" << report::Slug(r.type) << ".png)\n\n";
  s << "### Command and joint tracking\n\nOne rollout per policy and terrain type: the first "
       "trial at difficulty 100 % (else the largest difficulty run) and the lowest commanded "
       "velocity. Top: commanded (dashed) and measured base velocities; bottom: the left-front "
       "leg's joint positions and PD targets.\n\n";
  for (const auto& f : figures)
    s << "#### " << f.heading << "\n\n"
      << f.title << ".\n\n![" << f.heading << "](" << f.tracking_png << ")\n\n[All "
      << e.rollouts.num_joints() << " joints](" << f.joints_png << ")\n\n";
  s << "### Training curves\n\n";
  if (have_training_curves)
    s << "![training curves](training_curves.png)\n\n";
  else
    s << "No policy file with a training log was found.\n\n";
  if (!inputs.curriculum_tables.empty())
    s << "### Curriculum outcomes at the end of training\n\nPer terrain level, over the last "
      << kCurriculumTableIterations
      << " iterations of training: the share of robot steps spent there, the curriculum episodes "
         "that ended there, and of those the falls, promotions (walked more than half a tile), "
         "demotions (walked less than half the commanded distance; at level 0 the level stays "
         "0) and the rest, neither. A robot promoted from the top level restarts on a random "
         "level.\n\n";
  for (const auto& [name, table] : inputs.curriculum_tables)
    s << "#### " << name << "\n\n" << report::ToMarkdown(table) << "\n";
  for (const std::string& png : inputs.high_level_curves)
    s << "![high-level training curves](" << png << ")\n\n";
  for (const auto& note : inputs.notes) s << "- " << note << "\n";
  if (!inputs.notes.empty()) s << "\n";

  s << "## How this was produced\n\n"
    << "```sh\nmtac report --in " << options.in.string() << " --out " << options.out.string()
    << " --paper " << options.paper.string() << "\n```\n\n"
    << "- Evaluation file: " << Code(options.in.string()) << ", schema " << p.schema << " v"
    << p.schema_version << ", stage " << p.stage << " v" << p.stage_version << ", mtac "
    << p.mtac_version << ", git " << Code(p.git_commit) << (p.git_dirty ? " (dirty)" : "")
    << ", created " << p.created_utc << ", seed " << p.seed << ".\n"
    << "- Paper values: " << Code(options.paper.string())
    << (paper.source.empty() ? "" : " (" + paper.source + ")") << ".\n";
  if (!inputs.terrains.empty()) {
    s << "- Terrain files:";
    for (size_t i = 0; i < inputs.terrains.size(); ++i)
      s << (i ? ", " : " ") << Code(inputs.terrains[i]);
    s << ".\n";
  }
  s << "\n";
  if (!inputs.policies.empty() || !inputs.others.empty()) {
    report::Table t;
    t.header = {"policy file", "used by", "name",       "profile", "robots",
                "iterations",  "seed",    "git commit", "created"};
    const auto count = [](int64_t n) { return n > 0 ? std::to_string(n) : std::string("-"); };
    for (const auto* list : {&inputs.policies, &inputs.others})
      for (const auto& info : *list)
        t.AddRow({Code(info.path), info.used_by, info.name, info.profile, count(info.num_envs),
                  (info.iteration >= 0 ? std::to_string(info.iteration) : std::string("-")) +
                      (info.max_iterations > 0 ? " of " + std::to_string(info.max_iterations)
                                               : std::string()),
                  std::to_string(info.seed), Code(info.git_commit), info.created_utc});
    s << "Policies (the profile and --set overrides their training recorded; for files written "
         "before those were recorded, the profile whose training budget matches, from "
      << Code(options.profiles_dir.string()) << ", marked \"by budget\"):\n\n"
      << report::ToMarkdown(t) << "\n";
  }
  s << "The sweep config (" << Code("config_yaml") << " of the evaluation file):\n\n```yaml\n"
    << p.config_yaml << (p.config_yaml.empty() || p.config_yaml.back() == '\n' ? "" : "\n")
    << "```\n";
  return s.str();
}

}  // namespace

ReportSummary RunReport(const ReportOptions& options) {
  // Read and check every input before writing anything.
  const eval::PaperResults paper = eval::LoadPaperResults(options.paper);
  const report::Evaluation e = report::ReadEvaluation(options.in);
  const std::vector<report::Cell> cells = report::GroupCells(e);
  const std::vector<std::string> terrains = TerrainOrder(cells);
  std::vector<TerrainReport> reports;
  for (const auto& type : terrains)
    reports.push_back(type == kTestMap ? TestMapTable(e, cells, paper)
                                       : TerrainTable(e, cells, paper, type));
  const report::Table raw = RawCells(e, cells, paper);
  const std::vector<TrackingFigure> figures = PlanTrackingFigures(e, terrains, paper);
  Inputs inputs = ReadInputs(e, options.profiles_dir);

  ReportSummary summary;
  summary.num_trials = static_cast<int64_t>(e.trials.size());
  summary.num_cells = static_cast<int64_t>(cells.size());
  const auto write = [&](const std::string& name, const std::string& text) {
    report::WriteTextFileAtomic(options.out / name, text);
    summary.files.push_back(options.out / name);
  };
  for (const auto& r : reports) {
    const std::string stem = "table_" + report::Slug(r.type);
    write(stem + ".md", "## " + r.table.caption + "\n\n" + report::ToMarkdown(r.table));
    write(stem + ".tex", report::ToLatex(r.table));
    write(stem + ".csv", report::ToCsv(r.table));
  }
  write("completion_rates.csv", report::ToCsv(raw));
  for (const auto& r : reports) {
    const auto png = options.out / ("completion_" + report::Slug(r.type) + ".png");
    report::WriteCompletionChart(
        r.type == kTestMap ? "Integrated test map: success rates" : r.table.caption, r.groups,
        r.series, r.bars, png);
    summary.files.push_back(png);
  }
  for (const auto& f : figures) {
    report::WriteTrackingPlot(e, f.row, f.title, options.out / f.tracking_png);
    report::WriteJointGridPlot(e, f.row, f.title, options.out / f.joints_png);
    summary.files.push_back(options.out / f.tracking_png);
    summary.files.push_back(options.out / f.joints_png);
  }
  bool have_curves = false;
  if (!inputs.policies.empty()) {
    std::vector<std::filesystem::path> files;
    for (const auto& info : inputs.policies) files.push_back(info.path);
    try {
      report::WriteTrainingCurves(files, options.out / "training_curves.png");
      summary.files.push_back(options.out / "training_curves.png");
      have_curves = true;
    } catch (const Error& error) {
      inputs.notes.push_back(std::string("training curves failed: ") + error.what());
    }
    for (const auto& info : inputs.policies) {
      try {
        report::Table table = report::CurriculumOutcomeTable(info.path, kCurriculumTableIterations);
        if (!table.rows.empty())
          inputs.curriculum_tables.emplace_back(info.name + " (`" + info.path + "`)",
                                                std::move(table));
      } catch (const Error& error) {
        inputs.notes.push_back("`" + info.path + "`: no curriculum table: " + error.what());
      }
    }
  }
  // The high-level controllers' own training logs.
  for (const auto& info : inputs.others) {
    std::string schema;
    try {
      schema = h5::Reader(info.path).GetStringAttribute("/", "schema");
    } catch (const Error&) {
      continue;
    }
    if (schema != hrl::kHighPolicySchema) continue;
    const std::string png = "training_curves_" + report::Slug(info.name) + ".png";
    try {
      report::WriteHighLevelTrainingCurves(info.path, options.out / png);
      summary.files.push_back(options.out / png);
      inputs.high_level_curves.push_back(png);
    } catch (const Error& error) {
      inputs.notes.push_back("`" + info.path +
                             "`: high-level training curves failed: " + error.what());
    }
  }
  write("README.md", Readme(options, e, cells, reports, figures, inputs, have_curves, paper));
  summary.notes = inputs.notes;
  return summary;
}

}  // namespace mtac::stages
