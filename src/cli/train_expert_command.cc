#include "cli/train_expert_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/config_options.h"
#include "cli/training_freshness.h"
#include "policy/policy_file.h"
#include "policy/train_expert_continuation.h"
#include "stages/train_expert_stage.h"

namespace mtac::cli {
namespace {

std::atomic<bool> g_stop_requested{false};
extern "C" void RequestTrainExpertStop(int) { g_stop_requested.store(true); }

}  // namespace

void AddTrainExpertCommand(CLI::App& app) {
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
      "train-expert",
      "Train a locomotion policy with PPO (a terrain expert or the generalist baseline)");
  AddConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Policy file (default: artifacts/policies/NAME.h5)");
  command->add_flag(
      "--resume", options->resume,
      "Continue training from --out (same config, but for train.* and schedules that change "
      "only iterations after the stored run's last)");
  command->add_option("--threads", options->threads, "Worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--quiet", options->quiet, "No per-iteration progress lines");
  command->add_flag("--force", options->force,
                    "Train from scratch even when --out is up to date or resumable");
  command->callback([options] {
    const auto config =
        config::Load<policy::TrainExpertConfig>(MakeLoadRequest(options->config, "train_expert"));
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    stages::TrainExpertOptions run;
    run.out = options->out.empty()
                  ? std::filesystem::path("artifacts/policies") / (config.name + ".h5")
                  : options->out;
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
    run.stop = &g_stop_requested;
    std::signal(SIGINT, RequestTrainExpertStop);
    std::signal(SIGTERM, RequestTrainExpertStop);
    const auto s = stages::RunTrainExpert(config, yaml, run);
    std::printf(
        "train-expert: %s %s at iteration %lld in %.1f s; reward/step %.4f, terrain level %.2f, "
        "velocity error %.3f m/s; wrote %s\n",
        config.name.c_str(), s.interrupted ? "interrupted" : "finished",
        static_cast<long long>(s.iterations_done), s.wall_time_s, s.final_mean_reward,
        s.final_terrain_level, s.final_lin_vel_error_mps, run.out.c_str());
    if (s.interrupted) {
      std::printf("train-expert: continue with the same command and --resume\n");
      std::exit(130);
    }
  });
}

}  // namespace mtac::cli
