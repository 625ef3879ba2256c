#include "stages/train_high_stage.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/mpi_world.h"
#include "core/provenance.h"
#include "hrl/high_level_trainer.h"
#include "hrl/high_policy_file.h"
#include "rl/training_session.h"
#include "sim/math_environment.h"

namespace mtac::stages {
namespace {

void CheckResumable(const h5::Reader& reader, const hrl::TrainHighConfig& config) {
  hrl::TrainHighConfig stored = config::LoadStoredConfig<hrl::TrainHighConfig>(
      reader.GetStringAttribute("/", "config_yaml"), reader.path().string() + ": config_yaml");
  stored.train = config.train;
  if (config::ToYaml(stored) != config::ToYaml(config))
    throw Error(reader.path().string() +
                ": cannot resume: the high-level policy was trained with another config (only "
                "train.* may change); run without --resume to start again");
}

}  // namespace

TrainHighSummary RunTrainHigh(const hrl::TrainHighConfig& config, const std::string& config_yaml,
                              const TrainHighOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const rl::DataParallel& parallel = options.parallel;
  std::unique_ptr<hrl::HighLevelTrainer> trainer_owner;
  std::unique_ptr<rl::TrainingSession> session_owner;
  // Everything that can fail on bad input is loaded before training starts, on every rank.
  mpi::RunAgreed([&] {
    std::unique_ptr<h5::Reader> resume_from;
    if (options.resume) {
      resume_from = std::make_unique<h5::Reader>(h5::Reader::OpenArtifact(
          options.out, hrl::kHighPolicySchema, hrl::kHighPolicySchemaVersion));
      CheckResumable(*resume_from, config);
    }
    trainer_owner = std::make_unique<hrl::HighLevelTrainer>(config, options.num_threads, parallel);
    session_owner = std::make_unique<rl::TrainingSession>(
        trainer_owner->LogColumns(),
        rl::TrainingSessionOptions{options.out, config.train.max_iterations,
                                   config.train.save_interval, options.stop,
                                   options.quiet || parallel.rank != 0, parallel.rank == 0},
        start);
    if (resume_from) {
      trainer_owner->Load(*resume_from);
      session_owner->Resume(*resume_from, trainer_owner->iteration());
    }
  });
  hrl::HighLevelTrainer& trainer = *trainer_owner;
  rl::TrainingSession& session = *session_owner;
  const auto column = [&](const std::string& name) { return session.column(name); };
  const auto expert_shares = [&](const std::vector<double>& row) {
    std::vector<double> shares;
    for (const auto& name : trainer.experts().names)
      shares.push_back(row[column("expert_share_" + name)]);
    return shares;
  };

  rl::TrainingSteps steps;
  steps.iteration = [&] { return trainer.iteration(); };
  steps.model = &trainer.model();
  steps.run_iteration = [&] {
    return trainer.RunIteration([&] { return session.wall_time_s(); }, options.on_rollout);
  };
  steps.progress = [&](const std::vector<double>& row) {
    const std::vector<double> shares = expert_shares(row);
    std::string text;
    for (size_t e = 0; e < shares.size(); ++e) {
      char b[64];
      std::snprintf(b, sizeof(b), " %s %.2f", trainer.experts().names[e].c_str(), shares[e]);
      text += b;
    }
    char line[512];
    std::snprintf(line, sizeof(line),
                  "%s it %lld/%d | return %.2f | success %.2f | falls %.2f | goal in %.1f s | "
                  "v_err %.3f m/s | d %.2f s | experts%s | kl %.4f std %.3f | %.0f steps/s",
                  config.name.c_str(), static_cast<long long>(trainer.iteration()),
                  config.train.max_iterations, row[column("mean_return")],
                  row[column("success_rate")], row[column("fall_rate")],
                  row[column("time_to_goal_s")], row[column("lin_vel_error_mps")],
                  row[column("mean_duration_s")], text.c_str(), row[column("kl")],
                  row[column("action_std")], row[column("steps_per_s")]);
    return std::string(line);
  };
  steps.save = [&](h5::Writer& w, bool complete) {
    WriteProvenance(w, TrainHighHeader(config, config_yaml, complete, trainer.iteration()));
    w.SetAttribute("/", "name", config.name);
    WriteConfigRecipe(w, options.recipe);
    w.SetAttribute("/", "observation_size", static_cast<int64_t>(trainer.high_observation_size()));
    w.SetAttribute("/", "action_size", static_cast<int64_t>(trainer.high_action_size()));
    w.SetAttribute("/", "expert_names", trainer.experts().names);
    trainer.Save(w);
  };
  if (parallel.size > 1) steps.prepare_save = [&] { trainer.GatherState(); };
  const rl::TrainingOutcome outcome = session.Run(steps);

  TrainHighSummary summary;
  if (!outcome.last_row.empty()) {
    summary.final_mean_return = outcome.last_row[column("mean_return")];
    summary.final_success_rate = outcome.last_row[column("success_rate")];
    summary.final_expert_shares = expert_shares(outcome.last_row);
  }
  summary.interrupted = outcome.interrupted;
  summary.iterations_done = outcome.iterations_done;
  summary.wall_time_s = outcome.wall_time_s;
  return summary;
}

}  // namespace mtac::stages
