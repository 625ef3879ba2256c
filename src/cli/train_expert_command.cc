#include "cli/train_expert_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/training_command.h"
#include "cli/training_freshness.h"
#include "cli/training_under_mpi.h"
#include "core/mpi_world.h"
#include "core/output_lock.h"
#include "policy/policy_file.h"
#include "policy/train_expert_continuation.h"
#include "stages/train_expert_stage.h"

namespace mtac::cli {
namespace {

// Whether to train: false when --out is up to date; sets run.resume when --out is a run this
// config continues. Prints what it decided.
bool DecideStart(const TrainingCommandOptions& options, const policy::TrainExpertConfig& config,
                 const std::string& yaml, stages::TrainExpertOptions& run) {
  run.resume = options.resume;
  if (options.resume || options.force) return true;
  const TrainingStart start = DecideTrainingStart(
      "train-expert", run.out,
      policy::TrainExpertHeader(config, yaml, /*complete=*/true, /*iteration=*/-1),
      config.train.max_iterations);
  if (start == TrainingStart::kSkip) return false;
  run.resume = start == TrainingStart::kResume;
  if (start == TrainingStart::kFromScratch && std::filesystem::exists(run.out)) {
    const std::string problem = policy::StoredRunProblem(run.out, config);
    if (problem.empty()) {
      std::printf(
          "train-expert: %s is a run this config continues (only its budget or later schedule "
          "changed); resuming it\n",
          run.out.c_str());
      run.resume = true;
    } else {
      std::printf("train-expert: %s is not continued (%s); training from scratch\n",
                  run.out.c_str(), problem.c_str());
    }
  }
  return true;
}

void PrintSummary(const policy::TrainExpertConfig& config, const stages::TrainExpertSummary& s,
                  const std::filesystem::path& out, const std::string& where) {
  std::printf(
      "train-expert: %s %s at iteration %lld in %.1f s%s; reward/step %.4f, terrain level %.2f, "
      "velocity error %.3f m/s; wrote %s\n",
      config.name.c_str(), s.interrupted ? "interrupted" : "finished",
      static_cast<long long>(s.iterations_done), s.wall_time_s, where.c_str(), s.final_mean_reward,
      s.final_terrain_level, s.final_lin_vel_error_mps, out.c_str());
}

}  // namespace

void AddTrainExpertCommand(CLI::App& app) {
  auto options = std::make_shared<TrainingCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "train-expert",
      "Train a locomotion policy with PPO (a terrain expert or the generalist baseline)");
  AddTrainingOptions(
      *command, *options, "Policy file (default: artifacts/policies/NAME.h5)",
      "Continue training from --out (same config, but for train.* and schedules that "
      "change only iterations after the stored run's last)");
  command->callback([options] {
    if (mpi::Size() > 1) {
      RunTrainingUnderMpi<policy::TrainExpertConfig, stages::TrainExpertOptions>(
          *options, "train-expert", "train_expert",
          [&](const auto& config, const auto& yaml, auto& run) {
            return DecideStart(*options, config, yaml, run);
          },
          stages::RunTrainExpert, PrintSummary);
      return;
    }
    const auto config =
        config::Load<policy::TrainExpertConfig>(MakeLoadRequest(options->config, "train_expert"));
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    stages::TrainExpertOptions run;
    run.out = TrainingOutput(*options, config.name);
    const OutputLock lock(run.out);
    if (!DecideStart(*options, config, yaml, run)) return;
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    run.recipe = {options->config.profile, options->config.sets};
    run.stop = InstallStopHandlers();
    const auto s = stages::RunTrainExpert(config, yaml, run);
    PrintSummary(config, s, run.out, "");
    ExitIfInterrupted("train-expert", s.interrupted);
  });
}

}  // namespace mtac::cli
