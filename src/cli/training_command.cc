#include "cli/training_command.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>

namespace mtac::cli {
namespace {

std::atomic<bool> g_stop_requested{false};
extern "C" void RequestTrainingStop(int) { g_stop_requested.store(true); }

}  // namespace

void AddTrainingOptions(CLI::App& command, TrainingCommandOptions& options,
                        const std::string& out_help, const std::string& resume_help) {
  AddConfigOptions(command, options.config);
  command.add_option("--out", options.out, out_help);
  command.add_flag("--resume", options.resume, resume_help);
  command.add_option("--threads", options.threads, "Worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  command.add_flag("--quiet", options.quiet, "No per-iteration progress lines");
  command.add_flag("--force", options.force,
                   "Train from scratch even when --out is up to date or resumable");
}

std::filesystem::path TrainingOutput(const TrainingCommandOptions& options,
                                     const std::string& config_name) {
  return options.out.empty() ? std::filesystem::path("artifacts/policies") / (config_name + ".h5")
                             : options.out;
}

const std::atomic<bool>* InstallStopHandlers() {
  std::signal(SIGINT, RequestTrainingStop);
  std::signal(SIGTERM, RequestTrainingStop);
  return &g_stop_requested;
}

void ExitIfInterrupted(const std::string& stage, bool interrupted) {
  if (!interrupted) return;
  std::printf("%s: continue with the same command and --resume\n", stage.c_str());
  throw ExitStatus{130};
}

}  // namespace mtac::cli
