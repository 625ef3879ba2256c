#include "report/report_readme.h"

#include <sstream>

#include "core/provenance.h"
#include "eval/trial_plan.h"
#include "report/curriculum_table.h"
#include "report/paired_comparison.h"
#include "report/report_text.h"

namespace mtac::report {
namespace {

std::string Code(const std::string& text) { return "`" + text + "`"; }

}  // namespace

std::string ReportReadme(const ReadmeSources& options, const Evaluation& e,
                         const std::vector<Cell>& cells, const std::vector<TerrainReport>& reports,
                         const std::vector<TrackingFigure>& figures, const ReplayPlan& replays,
                         const ReportInputs& inputs, bool have_training_curves,
                         const eval::PaperResults& paper) {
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
       "in a fall; distance is the mean forward progress from the start line.\n\n";
  if (!options.conclusion_file.empty()) {
    std::string text = options.conclusion;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    s << "## Conclusion\n\n"
      << "*Written for the reader from the tables below and docs/findings.md ("
      << Code(options.conclusion_file.string()) << "); everything after it is generated.*\n\n"
      << text << "\n\n";
  }
  s << "## Tables\n\n";
  for (const auto& r : reports) {
    s << "### " << r.table.caption << "\n\n" << ToMarkdown(r.table) << "\n";
    if (r.type == eval::kTestMapType)
      s << "The paper reports no numbers for the test map (\"not reported\"). \"experts on F\" "
           "is, for a policy with experts, the share of the time on terrain family F during which "
           "each expert drove the legs.\n\n";
    const std::string stem = "table_" + Slug(r.type);
    s << "Also as [CSV](" << stem << ".csv) and [LaTeX](" << stem << ".tex).\n\n";
  }
  s << PairedComparisonSection(e, cells);
  s << options.sim_to_sim;
  s << "Every cell with its raw numbers: [completion_rates.csv](completion_rates.csv).\n\n"
    << "## Figures\n\n### Completion rates\n\nBars: our completion rate; error bars: 95 % "
       "Wilson interval; diamonds: the paper's value.\n\n";
  for (const auto& r : reports) {
    s << "![" << r.table.caption << "](completion_" << Slug(r.type) << ".png)\n\n";
    for (const FilmstripPlan& f : replays.filmstrips)
      if (f.terrain_type == r.type)
        s << "![filmstrip, " << r.type << "](" << f.png << ")\n\n*" << f.caption
          << ", seen from its right side, " << Format("%.1f", f.from_s) << " to "
          << Format("%.1f", f.to_s) << " s ([replay](" << f.page << "))*\n\n";
  }
  if (!replays.replays.empty()) {
    s << "### Replays\n\nSelf-contained pages (`mtac view`; open in any browser, no network): "
         "the first finished and the first failed trial of every policy on every terrain. "
         "They are written by `mtac report` and not committed (about 1.5 MB each).\n\n"
      << "| policy | terrain | finished | failed |\n|---|---|---|---|\n";
    for (size_t i = 0; i < replays.replays.size();) {
      const ReplayLink& first = replays.replays[i];
      std::string finished = "-", failed = "-";
      size_t j = i;
      for (; j < replays.replays.size() && replays.replays[j].policy_label == first.policy_label &&
             replays.replays[j].terrain_type == first.terrain_type;
           ++j)
        (replays.replays[j].finished ? finished : failed) =
            "[" + replays.replays[j].label + "](" + replays.replays[j].file + ")";
      s << "| " << first.policy_label << " | " << first.terrain_type << " | " << finished << " | "
        << failed << " |\n";
      i = j;
    }
    s << "\n";
  }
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
    s << "#### " << name << "\n\n" << ToMarkdown(table) << "\n";
  for (const std::string& png : inputs.high_level_curves)
    s << "![high-level training curves](" << png << ")\n\n";
  for (const auto& note : inputs.notes) s << "- " << note << "\n";
  if (!inputs.notes.empty()) s << "\n";

  s << "## How this was produced\n\n"
    << "```sh\nmtac report --in " << options.in.string() << " --out " << options.out.string()
    << " --paper " << options.paper.string()
    << (options.conclusion_file.empty() ? "" : " --conclusion " + options.conclusion_file.string())
    << (options.sim_to_sim_file.empty() ? "" : " --sim-to-sim " + options.sim_to_sim_file.string());
  for (const auto& f : options.tracking_files) s << " --tracking " << f.string();
  s << "\n```\n\n"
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
    Table t;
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
      << ToMarkdown(t) << "\n";
  }
  s << "The sweep config (" << Code("config_yaml") << " of the evaluation file):\n\n```yaml\n"
    << p.config_yaml << (p.config_yaml.empty() || p.config_yaml.back() == '\n' ? "" : "\n")
    << "```\n";
  return s.str();
}

}  // namespace mtac::report
