#include "stages/train_expert_stage.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/hdf5_bytes.h"
#include "core/hdf5_file.h"
#include "core/mpi_world.h"
#include "core/provenance.h"
#include "env/locomotion_env.h"
#include "env/reward_schedule.h"
#include "policy/expert_training_log.h"
#include "policy/policy_file.h"
#include "policy/train_expert_continuation.h"
#include "rl/checkpoint.h"
#include "rl/on_policy_runner.h"
#include "rl/training_session.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {
namespace {

// The stored run must be one that `config` continues (policy/train_expert_continuation.h).
void CheckResumable(const h5::Reader& reader, const policy::TrainExpertConfig& config) {
  if (const std::string problem = policy::ResumeProblem(reader, config); !problem.empty())
    throw Error(reader.path().string() + ": cannot resume: " + problem +
                "; run without --resume to start again");
}

}  // namespace

TrainExpertSummary RunTrainExpert(const policy::TrainExpertConfig& config,
                                  const std::string& config_yaml,
                                  const TrainExpertOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const rl::DataParallel& parallel = options.parallel;
  std::shared_ptr<const sim::RobotModel> model;
  std::unique_ptr<env::LocomotionEnv> environment_owner;
  std::unique_ptr<rl::OnPolicyRunner> runner_owner;
  std::unique_ptr<rl::TrainingSession> session_owner;
  // Everything that can fail on bad input is loaded before training starts, on every rank.
  mpi::RunAgreed([&] {
    model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config.sim));
    std::shared_ptr<const terrain::TerrainMap> terrain;
    if (config.env.terrain.file != "plane")
      terrain = std::make_shared<const terrain::TerrainMap>(
          terrain::ReadTerrainFile(config.env.terrain.file));
    std::unique_ptr<h5::Reader> resume_from;
    if (options.resume) {
      resume_from = std::make_unique<h5::Reader>(h5::Reader::OpenArtifact(
          options.out, policy::kPolicySchema, policy::kPolicySchemaVersion));
      CheckResumable(*resume_from, config);
    }
    env::RobotBlock block;
    rl::Ppo::LocalEnvs(config.ppo.num_work_shards, config.env.num_envs, parallel, block.first,
                       block.count);
    environment_owner = std::make_unique<env::LocomotionEnv>(
        config.env, model, terrain, config.seed, options.num_threads, block);
    runner_owner = std::make_unique<rl::OnPolicyRunner>(config.ppo, *environment_owner, config.seed,
                                                        options.num_threads, parallel);
    session_owner = std::make_unique<rl::TrainingSession>(
        policy::ExpertLogColumns(environment_owner->num_terrain_levels()),
        rl::TrainingSessionOptions{options.out, config.train.max_iterations,
                                   config.train.save_interval, options.stop,
                                   options.quiet || parallel.rank != 0, parallel.rank == 0},
        start);
    if (resume_from) {
      rl::ReadLearnerState(*resume_from, *runner_owner);
      environment_owner->LoadState(*resume_from, "/env_state");
      // The per-level curriculum counts were added on 2026-12-17: a run from before resumes with
      // them unknown (NaN) for its earlier iterations.
      session_owner->Resume(*resume_from, runner_owner->iteration(), [](const std::string& c) {
        return c.starts_with("level_episodes_") || c.starts_with("level_falls_") ||
               c.starts_with("level_promotions_") || c.starts_with("level_demotions_");
      });
    }
  });
  env::LocomotionEnv& environment = *environment_owner;
  rl::OnPolicyRunner& runner = *runner_owner;
  rl::TrainingSession& session = *session_owner;

  const auto column = [&](const std::string& name) { return session.column(name); };
  rl::TrainingSteps steps;
  steps.iteration = [&] { return runner.iteration(); };
  steps.model = &runner.ppo().model();
  env::EnvStatistics last_statistics;
  rl::IterationStats last_iteration;
  steps.run_iteration = [&] {
    // The scales of the iteration about to run (its number in the log is iteration() + 1); a
    // function of the iteration alone, so that a resumed run continues the same schedule.
    environment.SetRewards(config.RewardsAt(runner.iteration() + 1));
    last_iteration = runner.RunIteration();
    // Every rank's statistics, added in robot order (one process: its own).
    const env::StatisticsParts parts = environment.TakeStatisticsParts();
    last_statistics =
        env::CombineStatistics(mpi::AllGather(parts.counts), mpi::AllGather(parts.robot_sums),
                               environment.num_terrain_levels());
    return policy::ExpertLogRow(last_iteration, last_statistics, environment.dt_s(),
                                session.wall_time_s());
  };
  steps.progress = [&](const std::vector<double>& row) {
    const rl::IterationStats& it = last_iteration;
    char line[512];
    std::snprintf(line, sizeof(line),
                  "%s it %lld/%d | reward/step %.4f | return %.2f | len %.0f | level %.2f | "
                  "v_err %.3f m/s | falls %.3f | swing %.2f s | sim fail %ld | kl %.4f lr %.1e "
                  "std %.3f | %.0f steps/s",
                  config.name.c_str(), static_cast<long long>(it.iteration),
                  config.train.max_iterations, row[column("mean_step_reward")],
                  it.mean_episode_return, it.mean_episode_length, row[column("terrain_level")],
                  row[column("lin_vel_error_mps")], row[column("fall_rate")],
                  row[column("mean_swing_time_s")], last_statistics.num_sim_failures,
                  it.update.mean_kl, it.update.learning_rate, it.mean_action_std, it.steps_per_s);
    return std::string(line);
  };
  // Data-parallel: every rank's block of the environment state, on rank 0 (docs/cluster.md).
  std::vector<std::string> gathered;
  steps.save = [&](h5::Writer& w, bool complete) {
    WriteProvenance(w, TrainExpertHeader(config, config_yaml, complete, runner.iteration()));
    w.SetAttribute("/", "name", config.name);
    WriteConfigRecipe(w, options.recipe);
    w.SetAttribute("/", "observation_size", static_cast<int64_t>(environment.observation_size()));
    w.SetAttribute("/", "action_size", static_cast<int64_t>(environment.action_size()));
    w.SetAttribute("/", "joint_names", model->config.joint_names);
    rl::WriteLearnerState(runner, w);
    if (parallel.size > 1) {
      const h5::OpenedBytes blocks(gathered);
      env::LocomotionEnv::MergeBlockStates(blocks.readers(), "/env_state", w);
    } else {
      environment.SaveState(w, "/env_state");
    }
  };
  if (parallel.size > 1)
    steps.prepare_save = [&] {
      runner.ppo().ExchangeActionNoiseStreams();
      gathered = mpi::GatherToRoot(
          h5::FileBytes([&](h5::Writer& w) { environment.SaveState(w, "/env_state"); }));
    };
  const rl::TrainingOutcome outcome = session.Run(steps);

  TrainExpertSummary summary;
  if (!outcome.last_row.empty()) {
    summary.final_mean_reward = outcome.last_row[column("mean_step_reward")];
    summary.final_terrain_level = outcome.last_row[column("terrain_level")];
    summary.final_lin_vel_error_mps = outcome.last_row[column("lin_vel_error_mps")];
  }
  summary.interrupted = outcome.interrupted;
  summary.iterations_done = outcome.iterations_done;
  summary.wall_time_s = outcome.wall_time_s;
  return summary;
}

}  // namespace mtac::stages
