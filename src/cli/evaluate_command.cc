#include "cli/evaluate_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/config_options.h"
#include "core/output_lock.h"
#include "core/up_to_date.h"
#include "eval/evaluation_file.h"
#include "stages/evaluate_stage.h"

namespace mtac::cli {

void AddEvaluateCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::filesystem::path out;
    int threads = 2;
    bool quiet = false;
    bool force = false;
    std::string engine;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "evaluate",
      "Run a sweep of policies x terrain x difficulty x speed x trials (evaluation rows and the "
      "test map); write per-trial results and rollouts (HDF5)");
  AddConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Evaluation file (default: artifacts/eval/NAME.h5)");
  command->add_option("--threads", options->threads, "Worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  command
      ->add_option("--engine", options->engine,
                   "Physics engine of the trials: simbody (the training engine) or mujoco "
                   "(the sim-to-sim check); the same as --set trial.engine=NAME")
      ->check(CLI::IsMember({"simbody", "mujoco"}));
  command->add_flag("--quiet", options->quiet, "No progress lines");
  command->add_flag("--force", options->force, "Run even when --out is up to date");
  command->callback([options] {
    if (!options->engine.empty()) options->config.sets.push_back("trial.engine=" + options->engine);
    const auto config =
        config::Load<eval::SweepConfig>(MakeLoadRequest(options->config, "evaluate"));
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    stages::EvaluateOptions run;
    run.out = options->out.empty() ? std::filesystem::path("artifacts/eval") / (config.name + ".h5")
                                   : options->out;
    const OutputLock lock(run.out);
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    if (!options->force && CheckFreshness(run.out, eval::EvaluateHeader(config, yaml)).freshness ==
                               Freshness::kUpToDate) {
      std::printf("evaluate: %s is up to date\n", run.out.c_str());
      return;
    }
    const auto s = stages::RunEvaluate(config, yaml, run);
    std::printf("evaluate: %s: %d of %d trials finished in %.1f s; wrote %s\n", config.name.c_str(),
                s.num_successes, s.num_trials, s.wall_time_s, run.out.c_str());
  });
}

}  // namespace mtac::cli
