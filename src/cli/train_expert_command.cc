#include "cli/train_expert_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/training_command.h"
#include "cli/training_freshness.h"
#include "core/output_lock.h"
#include "policy/policy_file.h"
#include "policy/train_expert_continuation.h"
#include "stages/train_expert_stage.h"

namespace mtac::cli {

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
    run.resume = options->resume;
    if (!options->resume && !options->force) {
      const TrainingStart start = DecideTrainingStart(
          "train-expert", run.out,
          policy::TrainExpertHeader(config, yaml, /*complete=*/true, /*iteration=*/-1),
          config.train.max_iterations);
      if (start == TrainingStart::kSkip) return;
      run.resume = start == TrainingStart::kResume;
      if (start == TrainingStart::kFromScratch && std::filesystem::exists(run.out)) {
        const std::string problem = policy::StoredRunProblem(run.out, config);
        if (problem.empty()) {
          std::printf(
              "train-expert: %s is a run this config continues (only its budget or later "
              "schedule changed); resuming it\n",
              run.out.c_str());
          run.resume = true;
        } else {
          std::printf("train-expert: %s is not continued (%s); training from scratch\n",
                      run.out.c_str(), problem.c_str());
        }
      }
    }
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    run.recipe = {options->config.profile, options->config.sets};
    run.stop = InstallStopHandlers();
    const auto s = stages::RunTrainExpert(config, yaml, run);
    std::printf(
        "train-expert: %s %s at iteration %lld in %.1f s; reward/step %.4f, terrain level %.2f, "
        "velocity error %.3f m/s; wrote %s\n",
        config.name.c_str(), s.interrupted ? "interrupted" : "finished",
        static_cast<long long>(s.iterations_done), s.wall_time_s, s.final_mean_reward,
        s.final_terrain_level, s.final_lin_vel_error_mps, run.out.c_str());
    ExitIfInterrupted("train-expert", s.interrupted);
  });
}

}  // namespace mtac::cli
