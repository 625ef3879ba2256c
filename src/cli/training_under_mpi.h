#pragma once
// `mpirun -np N mtac train-expert|train-high ...` (docs/cluster.md), the command line's part for
// either stage: every rank loads the config; rank 0 takes the output lock and decides whether to
// skip, resume or start (AgreeToTrainUnderMpi: one agreed error line otherwise); every rank
// trains its block of the robots (RunRankOrAbort); rank 0 prints the summary.

#include <filesystem>
#include <memory>
#include <string>

#include "cli/config_options.h"
#include "cli/training_command.h"
#include "core/mpi_world.h"
#include "core/output_lock.h"

namespace mtac::cli {

// Config: the stage's config type, loaded from section `section`; Run: its options (out, resume,
// num_threads, quiet, recipe, stop, parallel). decide(config, yaml, run) -> whether to train,
// setting run.resume; train(config, yaml, run) -> the summary; print(config, summary, out,
// where) prints it.
template <class Config, class Run, class Decide, class Train, class Print>
void RunTrainingUnderMpi(const TrainingCommandOptions& options, const std::string& stage,
                         const std::string& section, const Decide& decide, const Train& train,
                         const Print& print) {
  Config config;
  std::string yaml;
  Run run;
  std::unique_ptr<OutputLock> lock;
  const auto load = [&] {
    ThrowUnless(!options.config.print_config, "--print-config: not under mpirun");
    config = config::Load<Config>(MakeLoadRequest(options.config, section));
    yaml = config::ToYaml(config);
    run.out = TrainingOutput(options, config.name);
    return yaml + "\n" + run.out.string() + (options.resume ? " resume" : "") +
           (options.force ? " force" : "");
  };
  const auto rank0_decides = [&](bool& resume) {
    lock = std::make_unique<OutputLock>(run.out);
    const bool go = decide(config, yaml, run);
    resume = run.resume;
    return go;
  };
  if (!AgreeToTrainUnderMpi(stage, load, rank0_decides, run.resume)) return;
  run.num_threads = options.threads;
  run.quiet = options.quiet;
  run.recipe = {options.config.profile, options.config.sets};
  run.stop = InstallStopHandlers();
  run.parallel = {mpi::Rank(), mpi::Size()};
  decltype(train(config, yaml, run)) summary;
  RunRankOrAbort([&] { summary = train(config, yaml, run); });
  if (mpi::Rank() != 0) {
    if (summary.interrupted) throw ExitStatus{130};
    return;
  }
  print(config, summary, run.out, " on " + std::to_string(mpi::Size()) + " ranks");
  ExitIfInterrupted(stage, summary.interrupted);
}

}  // namespace mtac::cli
