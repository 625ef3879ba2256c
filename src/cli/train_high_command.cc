#include "cli/train_high_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/training_command.h"
#include "cli/training_freshness.h"
#include "core/output_lock.h"
#include "hrl/high_policy_file.h"
#include "stages/train_high_stage.h"

namespace mtac::cli {

void AddTrainHighCommand(CLI::App& app) {
  auto options = std::make_shared<TrainingCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "train-high",
      "Train the MTAC high-level policy that chooses among frozen experts (PPO over decisions)");
  AddTrainingOptions(*command, *options,
                     "High-level policy file (default: artifacts/policies/NAME.h5)",
                     "Continue training from --out (same config; train.* may change)");
  command->callback([options] {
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
    run.resume = options->resume;
    if (!options->resume && !options->force) {
      const TrainingStart start = DecideTrainingStart(
          "train-high", run.out,
          hrl::TrainHighHeader(config, yaml, /*complete=*/true, /*iteration=*/-1),
          config.train.max_iterations);
      if (start == TrainingStart::kSkip) return;
      run.resume = start == TrainingStart::kResume;
    }
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    run.recipe = {options->config.profile, options->config.sets};
    run.stop = InstallStopHandlers();
    const auto s = stages::RunTrainHigh(config, yaml, run);
    std::printf(
        "train-high: %s %s at iteration %lld in %.1f s; success rate %.3f, return %.2f; "
        "wrote %s\n",
        config.name.c_str(), s.interrupted ? "interrupted" : "finished",
        static_cast<long long>(s.iterations_done), s.wall_time_s, s.final_success_rate,
        s.final_mean_return, run.out.c_str());
    ExitIfInterrupted("train-high", s.interrupted);
  });
}

}  // namespace mtac::cli
