#include "stages/report_stage.h"

#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "eval/paper_results.h"
#include "eval/trial_plan.h"
#include "hrl/high_policy_file.h"
#include "report/curriculum_table.h"
#include "report/high_level_training_plots.h"
#include "report/report_data.h"
#include "report/report_inputs.h"
#include "report/report_plots.h"
#include "report/report_readme.h"
#include "report/report_text.h"
#include "report/results_table.h"
#include "report/sim_to_sim.h"
#include "report/terrain_tables.h"
#include "report/tracking_figures.h"
#include "report/training_plots.h"
#include "stages/report_replays.h"
#include "view/replay.h"
#include "view/replay_page.h"

namespace mtac::stages {

std::vector<std::filesystem::path> RestoreReplays(const ReportOptions& options) {
  const report::Evaluation e = report::ReadEvaluation(options.in);
  const report::ReplayPlan plan =
      report::PlanReplays(e, report::TerrainOrder(report::GroupCells(e)));
  std::vector<std::pair<int64_t, std::string>> pages;  // (trial, page under out)
  for (const report::ReplayLink& link : plan.replays) pages.emplace_back(link.trial, link.file);
  for (const report::FilmstripPlan& f : plan.filmstrips) pages.emplace_back(f.trial, f.page);
  std::vector<std::filesystem::path> written;
  for (const auto& [trial, page] : pages) {
    const std::filesystem::path path = options.out / page;
    if (std::filesystem::exists(path)) continue;
    std::filesystem::create_directories(path.parent_path());
    WriteFileAtomic(path, view::ReplayPage(view::ReadEvaluationReplay(options.in, trial)));
    written.push_back(path);
  }
  return written;
}

ReportSummary RunReport(const ReportOptions& options) {
  // Read and check every input before writing anything.
  const eval::PaperResults paper = eval::LoadPaperResults(options.paper);
  std::string conclusion;
  if (!options.conclusion.empty()) {
    std::error_code ec;
    ThrowUnless(std::filesystem::is_regular_file(options.conclusion, ec),
                options.conclusion.string() + ": file not found; expected a Markdown file");
    std::ifstream in(options.conclusion);
    ThrowUnless(in.good(), options.conclusion.string() + ": cannot open file");
    std::stringstream text;
    text << in.rdbuf();
    conclusion = text.str();
    ThrowUnless(conclusion.find_first_not_of(" \n\t") != std::string::npos,
                options.conclusion.string() + ": empty; expected the report's conclusions");
  }
  const report::Evaluation e = report::ReadEvaluation(options.in);
  const std::vector<report::Cell> cells = report::GroupCells(e);
  const std::vector<std::string> terrains = report::TerrainOrder(cells);
  std::vector<report::TerrainReport> reports;
  for (const auto& type : terrains)
    reports.push_back(type == eval::kTestMapType ? report::TestMapTable(e, cells, paper)
                                                 : report::TerrainTable(e, cells, paper, type));
  const report::Table raw = report::RawCells(e, cells, paper);
  const std::vector<report::TrackingFigure> figures =
      report::PlanTrackingFigures(e, terrains, paper);
  report::ReportInputs inputs = report::ReadReportInputs(e, options.profiles_dir);
  std::optional<report::SimToSim> sim_to_sim;
  ThrowUnless(options.tracking.empty() || !options.sim_to_sim.empty(),
              "report: --tracking needs --sim-to-sim (the tracking table is part of it)");
  if (!options.sim_to_sim.empty()) {
    std::vector<report::TrackingRun> runs;
    for (const auto& path : options.tracking) runs.push_back(report::ReadTrackingRun(path));
    sim_to_sim = report::CompareEngines(e, cells, report::ReadEvaluation(options.sim_to_sim), runs);
  }

  ReportSummary summary;
  summary.num_trials = static_cast<int64_t>(e.trials.size());
  summary.num_cells = static_cast<int64_t>(cells.size());
  const auto write = [&](const std::string& name, const std::string& text) {
    WriteFileAtomic(options.out / name, text);
    summary.files.push_back(options.out / name);
  };
  for (const auto& r : reports) {
    const std::string stem = "table_" + report::Slug(r.type);
    write(stem + ".md", "## " + r.table.caption + "\n\n" + report::ToMarkdown(r.table));
    write(stem + ".tex", report::ToLatex(r.table));
    write(stem + ".csv", report::ToCsv(r.table));
  }
  write("completion_rates.csv", report::ToCsv(raw));
  if (sim_to_sim) {
    sim_to_sim->completion.caption = "Sim-to-sim: completion in Simbody and MuJoCo";
    write("table_sim_to_sim.md", report::ToMarkdown(sim_to_sim->completion));
    write("table_sim_to_sim.tex", report::ToLatex(sim_to_sim->completion));
    write("table_sim_to_sim.csv", report::ToCsv(sim_to_sim->completion));
    if (!sim_to_sim->tracking.rows.empty()) {
      sim_to_sim->tracking.caption = "Sim-to-sim: velocity tracking on flat ground";
      write("table_sim_to_sim_tracking.md", report::ToMarkdown(sim_to_sim->tracking));
      write("table_sim_to_sim_tracking.csv", report::ToCsv(sim_to_sim->tracking));
    }
  }
  for (const auto& r : reports) {
    const auto png = options.out / ("completion_" + report::Slug(r.type) + ".png");
    report::WriteCompletionChart(
        r.type == eval::kTestMapType ? "Integrated test map: success rates" : r.table.caption,
        r.groups, r.series, r.bars, png);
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
        report::Table table =
            report::CurriculumOutcomeTable(info.path, report::kCurriculumTableIterations);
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
  const report::ReplayPlan replays = WriteReplayMedia(
      options.in, options.out, report::PlanReplays(e, terrains), summary.files, inputs.notes);
  report::ReadmeSources sources;
  sources.in = options.in;
  sources.out = options.out;
  sources.paper = options.paper;
  sources.profiles_dir = options.profiles_dir;
  sources.conclusion_file = options.conclusion;
  sources.conclusion = conclusion;
  if (sim_to_sim) {
    sources.sim_to_sim = report::SimToSimSection(*sim_to_sim, options.sim_to_sim);
    sources.sim_to_sim_file = options.sim_to_sim;
    sources.tracking_files = options.tracking;
  }
  write("README.md", report::ReportReadme(sources, e, cells, reports, figures, replays, inputs,
                                          have_curves, paper));
  summary.notes = inputs.notes;
  return summary;
}

}  // namespace mtac::stages
