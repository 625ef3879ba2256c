#include "cli/training_command.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "core/mpi_world.h"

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

bool AgreeToTrainUnderMpi(const std::string& stage, const std::function<std::string()>& load,
                          const std::function<bool(bool& resume)>& decide, bool& resume) {
  std::string identity;
  int train = 1;
  mpi::RunAgreed([&] {
    identity = load();
    if (mpi::Rank() == 0) train = decide(resume);
  });
  // A rank launched with other arguments would silently train another batch.
  if (const int r = mpi::FirstRankDiffering(identity); r >= 0)
    throw mpi::AgreedError("mpirun: rank " + std::to_string(r) +
                           " was given another run than rank 0 (config, --set, --profile, "
                           "--out, --resume or --force differ): every rank of " +
                           stage + " must train the same run");
  resume = mpi::Broadcast(resume ? 1 : 0) != 0;
  return mpi::Broadcast(train) != 0;
}

void RunRankOrAbort(const std::function<void()>& train) {
  try {
    train();
  } catch (const mpi::AgreedError&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mtac: error: %s (rank %d)\n", e.what(), mpi::Rank());
    std::fflush(stderr);
    mpi::Abort(1);
  }
}

void ExitIfInterrupted(const std::string& stage, bool interrupted) {
  if (!interrupted) return;
  std::printf("%s: continue with the same command and --resume\n", stage.c_str());
  throw ExitStatus{130};
}

}  // namespace mtac::cli
