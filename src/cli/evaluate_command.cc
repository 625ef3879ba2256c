#include "cli/evaluate_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/config_options.h"
#include "core/error.h"
#include "core/output_lock.h"
#include "core/up_to_date.h"
#include "eval/evaluation_file.h"
#include "stages/evaluate_stage.h"
#include "stages/merge_eval_stage.h"

namespace mtac::cli {

void AddEvaluateCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::filesystem::path out;
    int threads = 2;
    bool quiet = false;
    bool force = false;
    std::string engine;
    std::string shard;  // "i/N"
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
  command->add_option("--shard", options->shard,
                      "Run shard i of N (every N-th trial from trial i) into a shard file for "
                      "mtac merge-eval, e.g. 0/4 (docs/cluster.md)");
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
    if (!options->shard.empty()) {
      const size_t slash = options->shard.find('/');
      const auto number = [&](const std::string& text) {
        ThrowUnless(!text.empty() && text.find_first_not_of("0123456789") == std::string::npos &&
                        text.size() < 7,
                    "--shard " + options->shard + ": expected i/N with 0 <= i < N, e.g. 0/4");
        return std::stoi(text);
      };
      ThrowUnless(slash != std::string::npos,
                  "--shard " + options->shard + ": expected i/N with 0 <= i < N, e.g. 0/4");
      run.shard_index = number(options->shard.substr(0, slash));
      run.shard_count = number(options->shard.substr(slash + 1));
      ThrowUnless(run.shard_count >= 1 && run.shard_index < run.shard_count,
                  "--shard " + options->shard + ": expected i/N with 0 <= i < N, e.g. 0/4");
    }
    const bool sharded = run.shard_count > 1;
    const std::string stem = config.name + (sharded ? ".shard" + std::to_string(run.shard_index) +
                                                          "of" + std::to_string(run.shard_count)
                                                    : "");
    run.out = options->out.empty() ? std::filesystem::path("artifacts/eval") / (stem + ".h5")
                                   : options->out;
    const OutputLock lock(run.out);
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    const ArtifactHeader header =
        sharded ? eval::EvaluateShardHeader(config, yaml, run.shard_index, run.shard_count)
                : eval::EvaluateHeader(config, yaml);
    if (!options->force && CheckFreshness(run.out, header).freshness == Freshness::kUpToDate) {
      std::printf("evaluate: %s is up to date\n", run.out.c_str());
      return;
    }
    const auto s = stages::RunEvaluate(config, yaml, run);
    std::printf("evaluate: %s: %d of %d trials finished in %.1f s; wrote %s\n", config.name.c_str(),
                s.num_successes, s.num_trials, s.wall_time_s, run.out.c_str());
  });
}

void AddMergeEvalCommand(CLI::App& app) {
  auto options = std::make_shared<stages::MergeEvalOptions>();
  CLI::App* command = app.add_subcommand(
      "merge-eval",
      "Join the shard files of one sweep (mtac evaluate --shard i/N) into its evaluation file");
  command->add_option("--in", options->shards, "Shard files, all N of them (repeatable)")
      ->required();
  command->add_option("--out", options->out, "Evaluation file (artifacts/eval/NAME.h5)")
      ->required();
  command->callback([options] {
    const OutputLock lock(options->out);
    const int64_t n = stages::RunMergeEval(*options);
    std::printf("merge-eval: %lld trials from %zu shards; wrote %s\n", static_cast<long long>(n),
                options->shards.size(), options->out.c_str());
  });
}

}  // namespace mtac::cli
