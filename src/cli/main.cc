// mtac: one binary, one subcommand per pipeline stage. Errors are one line on stderr,
// "mtac: error: <message>", with exit status 1 (2 for command-line usage errors).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli/evaluate_command.h"
#include "cli/play_command.h"
#include "cli/report_command.h"
#include "cli/terrain_command.h"
#include "cli/tool_commands.h"
#include "cli/train_expert_command.h"
#include "cli/train_high_command.h"
#include "core/error.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "mtac: hierarchical multi-gait terrain-adaptive quadruped control, reproduced on CPU"};
  app.set_version_flag("--version", std::string("mtac ") + mtac::version_info::kMtacVersion + " (" +
                                        mtac::version_info::kGitCommit +
                                        (mtac::version_info::kGitDirty ? ", dirty)" : ")"));
  app.require_subcommand(1);
  mtac::cli::AddTerrainCommand(app);
  mtac::cli::AddTrainExpertCommand(app);
  mtac::cli::AddTrainHighCommand(app);
  mtac::cli::AddEvaluateCommand(app);
  mtac::cli::AddReportCommand(app);
  mtac::cli::AddPlayCommand(app);
  mtac::cli::AddPlotTrainingCommand(app);
  mtac::cli::AddRobotInfoCommand(app);
  mtac::cli::AddMathEnvCommand(app);
  mtac::cli::AddBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const mtac::Error& e) {
    std::fprintf(stderr, "mtac: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mtac: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
