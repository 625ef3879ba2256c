#include "cli/report_command.h"

#include <cstdio>
#include <memory>

#include "stages/report_stage.h"

namespace mtac::cli {

void AddReportCommand(CLI::App& app) {
  auto o = std::make_shared<stages::ReportOptions>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Comparison tables (Markdown, LaTeX, CSV), figures and a README from an evaluation file");
  command->add_option("--in", o->in, "Evaluation file (artifacts/eval/NAME.h5)")->required();
  command->add_option("--out", o->out, "Report folder (reports/NAME/)")->required();
  command->add_option("--paper", o->paper, "The paper's reported completion rates")
      ->capture_default_str();
  command
      ->add_option("--profiles", o->profiles_dir,
                   "Profile folder, to name the training profile of each policy")
      ->capture_default_str();
  command->add_flag_function(
      "--force", [](int64_t) {},
      "Accepted for the pipeline's FORCE=1; the report is always rewritten (it takes seconds)");
  command->callback([o] {
    const auto s = stages::RunReport(*o);
    std::printf("report: %lld trials in %lld cells; wrote %zu files to %s (see %s)\n",
                static_cast<long long>(s.num_trials), static_cast<long long>(s.num_cells),
                s.files.size(), o->out.c_str(), (o->out / "README.md").c_str());
    for (const auto& note : s.notes) std::printf("report: note: %s\n", note.c_str());
  });
}

}  // namespace mtac::cli
