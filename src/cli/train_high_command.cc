#include "cli/train_high_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/training_command.h"
#include "cli/training_freshness.h"
#include "cli/training_under_mpi.h"
#include "core/mpi_world.h"
#include "core/output_lock.h"
#include "hrl/high_policy_file.h"
#include "stages/train_high_stage.h"

namespace mtac::cli {
namespace {

// Whether to train: false when --out is up to date; sets run.resume when it is resumable.
bool DecideStart(const TrainingCommandOptions& options, const hrl::TrainHighConfig& config,
                 const std::string& yaml, stages::TrainHighOptions& run) {
  run.resume = options.resume;
  if (options.resume || options.force) return true;
  const TrainingStart start = DecideTrainingStart(
      "train-high", run.out, hrl::TrainHighHeader(config, yaml, /*complete=*/true, -1),
      config.train.max_iterations);
  if (start == TrainingStart::kSkip) return false;
  run.resume = start == TrainingStart::kResume;
  return true;
}

void PrintSummary(const hrl::TrainHighConfig& config, const stages::TrainHighSummary& s,
                  const std::filesystem::path& out, const std::string& where) {
  std::printf(
      "train-high: %s %s at iteration %lld in %.1f s%s; success rate %.3f, return %.2f; "
      "wrote %s\n",
      config.name.c_str(), s.interrupted ? "interrupted" : "finished",
      static_cast<long long>(s.iterations_done), s.wall_time_s, where.c_str(), s.final_success_rate,
      s.final_mean_return, out.c_str());
}

}  // namespace

void AddTrainHighCommand(CLI::App& app) {
  auto options = std::make_shared<TrainingCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "train-high",
      "Train the MTAC high-level policy that chooses among frozen experts (PPO over decisions)");
  AddTrainingOptions(*command, *options,
                     "High-level policy file (default: artifacts/policies/NAME.h5)",
                     "Continue training from --out (same config; train.* may change)");
  command->callback([options] {
    if (mpi::Size() > 1) {
      RunTrainingUnderMpi<hrl::TrainHighConfig, stages::TrainHighOptions>(
          *options, "train-high", "train_high",
          [&](const auto& config, const auto& yaml, auto& run) {
            return DecideStart(*options, config, yaml, run);
          },
          stages::RunTrainHigh, PrintSummary);
      return;
    }
    const auto config =
        config::Load<hrl::TrainHighConfig>(MakeLoadRequest(options->config, "train_high"));
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    stages::TrainHighOptions run;
    run.out = TrainingOutput(*options, config.name);
    const OutputLock lock(run.out);
    if (!DecideStart(*options, config, yaml, run)) return;
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    run.recipe = {options->config.profile, options->config.sets};
    run.stop = InstallStopHandlers();
    const auto s = stages::RunTrainHigh(config, yaml, run);
    PrintSummary(config, s, run.out, "");
    ExitIfInterrupted("train-high", s.interrupted);
  });
}

}  // namespace mtac::cli
