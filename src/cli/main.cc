// mtac: one binary, one subcommand per pipeline stage. Errors are one line on stderr,
// "mtac: error: <message>", with exit status 1 (2 for command-line usage errors).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/evaluate_command.h"
#include "cli/export_command.h"
#include "cli/play_command.h"
#include "cli/report_command.h"
#include "cli/terrain_command.h"
#include "cli/tool_commands.h"
#include "cli/train_expert_command.h"
#include "cli/train_high_command.h"
#include "cli/training_command.h"
#include "cli/view_command.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/mpi_world.h"
#include "core/version.h"

namespace {

// Every error is one line (docs/configuration.md): line breaks inside a message, from a multi-line
// YAML value or a file name, are written as "\n".
std::string OneLine(const std::string& message) {
  std::string line;
  for (char c : message) {
    if (c == '\n')
      line += "\\n";
    else if (c == '\r')
      line += "\\r";
    else
      line += c;
  }
  return line;
}

// MPI from the first line of main to its last (core/mpi_world.h).
struct MpiSession {
  MpiSession(int* argc, char*** argv) { mtac::mpi::Init(argc, argv); }
  ~MpiSession() { mtac::mpi::Finalize(); }
};

// Under mpirun every rank has the same error (evaluate and train-expert agree on it,
// mpi::AgreeOnError): rank 0 alone prints it, so that it is one line.
void PrintError(const std::string& message) {
  if (mtac::mpi::Rank() == 0) std::fprintf(stderr, "mtac: error: %s\n", OneLine(message).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const MpiSession mpi(&argc, &argv);
  mtac::h5::PrepareHdf5();
  // Only evaluate, the two trainings and bench train divide their work among the ranks of an
  // mpirun; any other command would run as N copies writing the same files.
  if (mtac::mpi::Size() > 1) {
    std::vector<std::string> words;  // the command and its subcommand
    for (int i = 1; i < argc && words.size() < 2; ++i)
      if (argv[i][0] != '-') words.push_back(argv[i]);
    const std::string command = words.empty() ? "" : words[0];
    const bool bench_train = command == "bench" && words.size() == 2 && words[1] == "train";
    if (command != "evaluate" && command != "train-expert" && command != "train-high" &&
        !bench_train) {
      PrintError(
          "mpirun: only `mtac evaluate`, `mtac train-expert`, `mtac train-high` and "
          "`mtac bench train` run under mpirun (got '" +
          command + "'); run it as one process (docs/cluster.md)");
      return 1;
    }
  }
  CLI::App app{
      "mtac: hierarchical multi-gait terrain-adaptive quadruped control, reproduced on CPU"};
  app.set_version_flag("--version", std::string("mtac ") + mtac::version_info::kMtacVersion + " (" +
                                        mtac::version_info::kGitCommit +
                                        (mtac::version_info::kGitDirty ? ", dirty)" : ")"));
  app.require_subcommand(1);
  // Usage errors: one line, like every other error, and exit status 2 (CLI11's own codes are
  // 100 and up, and its default message adds a second line).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "mtac: error: " + OneLine(e.what()) + " (see mtac --help)\n";
  });
  mtac::cli::AddTerrainCommand(app);
  mtac::cli::AddTrainExpertCommand(app);
  mtac::cli::AddTrainHighCommand(app);
  mtac::cli::AddEvaluateCommand(app);
  mtac::cli::AddMergeEvalCommand(app);
  mtac::cli::AddReportCommand(app);
  mtac::cli::AddPlayCommand(app);
  mtac::cli::AddViewCommand(app);
  mtac::cli::AddExportCommand(app);
  mtac::cli::AddPlotTrainingCommand(app);
  mtac::cli::AddRobotInfoCommand(app);
  mtac::cli::AddMathEnvCommand(app);
  mtac::cli::AddBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);  // prints the help, the version or the error
    return status == 0 ? 0 : 2;
  } catch (const mtac::cli::ExitStatus& e) {
    return e.status;
  } catch (const std::exception& e) {  // mtac::Error and any other
    PrintError(e.what());
    return 1;
  }
  return 0;
}
