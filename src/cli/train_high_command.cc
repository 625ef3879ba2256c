#include "cli/train_high_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/config_options.h"
#include "cli/training_freshness.h"
#include "hrl/high_policy_file.h"
#include "stages/train_high_stage.h"

namespace mtac::cli {
namespace {

std::atomic<bool> g_stop_requested{false};
extern "C" void RequestStop(int) { g_stop_requested.store(true); }

}  // namespace

void AddTrainHighCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::filesystem::path out;
    bool resume = false;
    int threads = 2;
    bool quiet = false;
    bool force = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "train-high",
      "Train the MTAC high-level policy that chooses among frozen experts (PPO over decisions)");
  AddConfigOptions(*command, options->config);
  command->add_option("--out", options->out,
                      "High-level policy file (default: artifacts/policies/NAME.h5)");
  command->add_flag("--resume", options->resume,
                    "Continue training from --out (same config; train.* may change)");
  command->add_option("--threads", options->threads, "Worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--quiet", options->quiet, "No per-iteration progress lines");
  command->add_flag("--force", options->force,
                    "Train from scratch even when --out is up to date or resumable");
  command->callback([options] {
    const auto config =
        config::Load<hrl::TrainHighConfig>(MakeLoadRequest(options->config, "train_high"));
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    stages::TrainHighOptions run;
    run.out = options->out.empty()
                  ? std::filesystem::path("artifacts/policies") / (config.name + ".h5")
                  : options->out;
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
    run.stop = &g_stop_requested;
    std::signal(SIGINT, RequestStop);
    std::signal(SIGTERM, RequestStop);
    const auto s = stages::RunTrainHigh(config, yaml, run);
    std::printf(
        "train-high: %s %s at iteration %lld in %.1f s; success rate %.3f, return %.2f; "
        "wrote %s\n",
        config.name.c_str(), s.interrupted ? "interrupted" : "finished",
        static_cast<long long>(s.iterations_done), s.wall_time_s, s.final_success_rate,
        s.final_mean_return, run.out.c_str());
    if (s.interrupted) {
      std::printf("train-high: continue with the same command and --resume\n");
      std::exit(130);
    }
  });
}

}  // namespace mtac::cli
