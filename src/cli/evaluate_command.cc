#include "cli/evaluate_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/config_options.h"
#include "core/error.h"
#include "core/mpi_world.h"
#include "core/output_lock.h"
#include "core/up_to_date.h"
#include "eval/evaluation_file.h"
#include "stages/evaluate_stage.h"
#include "stages/merge_eval_stage.h"

namespace mtac::cli {

namespace {

struct Options {
  ConfigOptions config;
  std::filesystem::path out;
  int threads = 2;
  bool quiet = false;
  bool force = false;
  std::string engine;
  std::string shard;  // "i/N"
};

// The sweep config, --engine applied (it is --set trial.engine=NAME).
eval::SweepConfig LoadSweep(const Options& options) {
  ConfigOptions c = options.config;
  if (!options.engine.empty()) c.sets.push_back("trial.engine=" + options.engine);
  return config::Load<eval::SweepConfig>(MakeLoadRequest(c, "evaluate"));
}

// --out, or artifacts/eval/NAME.h5 (NAME.shardIofN.h5 for a shard of a sweep in N).
std::filesystem::path OutputPath(const Options& options, const eval::SweepConfig& config,
                                 int shard_index, int shard_count) {
  if (!options.out.empty()) return options.out;
  const std::string stem = config.name + (shard_count > 1 ? ".shard" + std::to_string(shard_index) +
                                                                "of" + std::to_string(shard_count)
                                                          : "");
  return std::filesystem::path("artifacts/eval") / (stem + ".h5");
}

// "i/N" with 0 <= i < N.
void ParseShard(const std::string& text, int& index, int& count) {
  const std::string what = "--shard " + text + ": expected i/N with 0 <= i < N, e.g. 0/4";
  const size_t slash = text.find('/');
  ThrowUnless(slash != std::string::npos, what);
  const auto number = [&](const std::string& part) {
    ThrowUnless(!part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
                    part.size() < 7,
                what);
    return std::stoi(part);
  };
  index = number(text.substr(0, slash));
  count = number(text.substr(slash + 1));
  ThrowUnless(count >= 1 && index < count, what);
}

// `mpirun -np N mtac evaluate ...`: rank r runs shard r of N into a file of its own beside --out,
// rank 0 merges the shards into --out (the file one process writes) and the shard files go. An
// error on any rank ends every rank with that rank's one-line error; nothing is left behind.
void RunEvaluateUnderMpi(const Options& options) {
  const int rank = mpi::Rank(), size = mpi::Size();
  const auto agree = [](const std::string& error) {
    const std::string first = mpi::AgreeOnError(error);
    if (!first.empty()) throw Error(first);
  };
  std::string error;
  eval::SweepConfig config;
  std::string yaml;
  std::filesystem::path out;
  int up_to_date = 0;
  try {
    ThrowUnless(options.shard.empty(), "--shard: not under mpirun (each rank is one shard)");
    ThrowUnless(!options.config.print_config, "--print-config: not under mpirun");
    config = LoadSweep(options);
    yaml = config::ToYaml(config);
    out = OutputPath(options, config, 0, 1);
    if (rank == 0)
      up_to_date = !options.force &&
                   CheckFreshness(
                       out, eval::EvaluateHeader(config, yaml, stages::SweepEngineIdentity(config)))
                           .freshness == Freshness::kUpToDate;
  } catch (const std::exception& e) {
    error = e.what();
  }
  agree(error);
  if (mpi::Broadcast(up_to_date)) {
    if (rank == 0) std::printf("evaluate: %s is up to date\n", out.c_str());
    return;
  }
  const auto shard_file = [&](int r) {
    return std::filesystem::path(out.string() + ".rank" + std::to_string(r) + "of" +
                                 std::to_string(size) + ".h5");
  };
  std::unique_ptr<OutputLock> lock;
  stages::EvaluateSummary summary;
  try {
    if (rank == 0) lock = std::make_unique<OutputLock>(out);
    stages::EvaluateOptions run;
    run.out = shard_file(rank);
    run.num_threads = options.threads;
    run.quiet = options.quiet;
    run.shard_index = rank;
    run.shard_count = size;
    summary = stages::RunEvaluate(config, yaml, run);
  } catch (const std::exception& e) {
    error = e.what();
  }
  const auto remove_shard = [&] {
    std::error_code ignored;
    std::filesystem::remove(shard_file(rank), ignored);
  };
  try {
    agree(error);
  } catch (...) {
    remove_shard();
    throw;
  }
  int64_t trials = 0;
  if (rank == 0) try {
      stages::MergeEvalOptions merge;
      for (int r = 0; r < size; ++r) merge.shards.push_back(shard_file(r));
      merge.out = out;
      trials = stages::RunMergeEval(merge);
    } catch (const std::exception& e) {
      error = e.what();
    }
  const std::string merged = mpi::AgreeOnError(error);  // every rank waits for the merge
  remove_shard();
  if (!merged.empty()) throw Error(merged);
  if (rank == 0)
    std::printf("evaluate: %s: %lld trials on %d ranks; wrote %s\n", config.name.c_str(),
                static_cast<long long>(trials), size, out.c_str());
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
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
    if (mpi::Size() > 1) {
      RunEvaluateUnderMpi(*options);
      return;
    }
    const auto config = LoadSweep(*options);
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    stages::EvaluateOptions run;
    if (!options->shard.empty()) ParseShard(options->shard, run.shard_index, run.shard_count);
    const bool sharded = run.shard_count > 1;
    run.out = OutputPath(*options, config, run.shard_index, run.shard_count);
    const OutputLock lock(run.out);
    run.num_threads = options->threads;
    run.quiet = options->quiet;
    const ArtifactHeader header =
        sharded ? eval::EvaluateShardHeader(config, yaml, run.shard_index, run.shard_count,
                                            stages::SweepEngineIdentity(config))
                : eval::EvaluateHeader(config, yaml, stages::SweepEngineIdentity(config));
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
