#pragma once
// What the two training commands (train-expert, train-high) share: their options (config,
// --out, --resume, --threads, --quiet, --force), the default output path, the clean stop on
// SIGINT / SIGTERM and the exit after an interrupted run.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/config_options.h"

namespace mtac::cli {

struct TrainingCommandOptions {
  ConfigOptions config;
  std::filesystem::path out;
  bool resume = false;
  int threads = 2;
  bool quiet = false;
  bool force = false;
};

// Registers the options on `command`; `out_help` and `resume_help` describe --out and --resume.
void AddTrainingOptions(CLI::App& command, TrainingCommandOptions& options,
                        const std::string& out_help, const std::string& resume_help);

// --out, or artifacts/policies/NAME.h5 for the config's name.
std::filesystem::path TrainingOutput(const TrainingCommandOptions& options,
                                     const std::string& config_name);

// Makes SIGINT and SIGTERM request a stop after the current iteration; the flag the trainer
// polls.
const std::atomic<bool>* InstallStopHandlers();

// Thrown to end mtac with `status` once the stack has unwound (so that locks and files are
// released); main returns it.
struct ExitStatus {
  int status = 0;
};

// After a run that a stop request interrupted: says how to continue and ends mtac with status 130
// (throws ExitStatus).
void ExitIfInterrupted(const std::string& stage, bool interrupted);

// Under `mpirun -np N` (docs/cluster.md), on every rank: `load` loads the config and returns the
// run's identity (the resolved config, --out, --resume, --force: what every rank must be given
// alike), then rank 0 alone runs `decide`, which takes the output lock, may print, and returns
// whether to train (false: --out is up to date) and sets `resume`. A failure of either on any rank
// ends every rank with that one line (mpi::AgreedError), as do ranks given different runs.
// Returns whether to train, with rank 0's `resume` on every rank.
bool AgreeToTrainUnderMpi(const std::string& stage, const std::function<std::string()>& load,
                          const std::function<bool(bool& resume)>& decide, bool& resume);
// Runs one rank's part of a training under mpirun. An mpi::AgreedError is rethrown (every rank
// has it); any other failure reached this rank only, so it is printed with the rank and every rank
// is ended at once (mpi::Abort), the last checkpoint kept.
void RunRankOrAbort(const std::function<void()>& train);

}  // namespace mtac::cli
