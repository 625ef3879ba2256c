#include "stages/train_expert_stage.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "env/locomotion_env.h"
#include "env/reward_schedule.h"
#include "policy/policy_file.h"
#include "rl/checkpoint.h"
#include "rl/on_policy_runner.h"
#include "rl/training_session.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "stages/train_expert_continuation.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {
namespace {

std::vector<std::string> LogColumns(int num_levels) {
  std::vector<std::string> columns = {"iteration",
                                      "mean_step_reward",
                                      "mean_episode_return",
                                      "mean_episode_length",
                                      "terrain_level",
                                      "lin_vel_error_mps",
                                      "yaw_rate_error_rad_per_s",
                                      "joint_target_error_rad",
                                      "fall_rate",
                                      "mean_swing_time_s",
                                      "touchdowns_per_robot_s",
                                      "surrogate_loss",
                                      "value_loss",
                                      "entropy",
                                      "kl",
                                      "learning_rate",
                                      "action_std",
                                      "collection_time_s",
                                      "learning_time_s",
                                      "steps_per_s",
                                      "wall_time_s",
                                      "sim_failures"};
  for (int t = 0; t < env::kNumRewardTerms; ++t)
    columns.push_back("reward_" + std::string(env::RewardTermName(t)));
  for (int l = 0; l < num_levels; ++l) columns.push_back("level_fraction_" + std::to_string(l));
  // Curriculum episodes ended per level in this iteration, and of those falls, promotions and
  // demotions (counts; the training report sums them over the last iterations).
  for (const char* what :
       {"level_episodes_", "level_falls_", "level_promotions_", "level_demotions_"})
    for (int l = 0; l < num_levels; ++l) columns.push_back(what + std::to_string(l));
  return columns;
}

std::vector<double> LogRow(const rl::IterationStats& it, const env::EnvStatistics& s, double dt_s,
                           int num_envs, double wall_time_s) {
  const double steps = std::max<long>(s.num_steps, 1);
  const double episodes = std::max<long>(s.num_episodes, 1);
  std::vector<double> row = {static_cast<double>(it.iteration),
                             s.sum_reward / steps,
                             it.mean_episode_return,
                             it.mean_episode_length,
                             s.sum_terrain_level / steps,
                             s.sum_lin_vel_error_mps / steps,
                             s.sum_yaw_rate_error_rad_per_s / steps,
                             s.sum_joint_target_error_rad / steps,
                             s.num_episodes ? s.num_terminations / episodes : 0.0,
                             s.num_first_contacts ? s.sum_swing_time_s / s.num_first_contacts : 0.0,
                             s.num_first_contacts / (steps * dt_s),
                             it.update.mean_surrogate_loss,
                             it.update.mean_value_loss,
                             it.update.mean_entropy,
                             it.update.mean_kl,
                             it.update.learning_rate,
                             it.mean_action_std,
                             it.collection_time_s,
                             it.learning_time_s,
                             it.steps_per_s,
                             wall_time_s,
                             static_cast<double>(s.num_sim_failures)};
  (void)num_envs;
  for (int t = 0; t < env::kNumRewardTerms; ++t)
    row.push_back(s.num_episodes ? s.episode_reward_terms[t] / episodes : 0.0);
  for (long count : s.level_counts) row.push_back(count / steps);
  for (const auto* counts :
       {&s.level_episodes, &s.level_falls, &s.level_promotions, &s.level_demotions})
    for (long count : *counts) row.push_back(static_cast<double>(count));
  return row;
}

// The stored run must be one that `config` continues (stages/train_expert_continuation.h).
void CheckResumable(const h5::Reader& reader, const policy::TrainExpertConfig& config) {
  if (const std::string problem = ResumeProblem(reader, config); !problem.empty())
    throw Error(reader.path().string() + ": cannot resume: " + problem +
                "; run without --resume to start again");
}

}  // namespace

ArtifactHeader TrainExpertHeader(const policy::TrainExpertConfig& config,
                                 const std::string& config_yaml, bool complete, int64_t iteration) {
  ArtifactHeader h{policy::kPolicySchema,
                   policy::kPolicySchemaVersion,
                   "train-expert",
                   policy::kTrainExpertStageVersion,
                   config_yaml,
                   config.seed,
                   {}};
  h.inputs.push_back(config.sim.urdf);
  if (config.env.terrain.file != "plane") h.inputs.push_back(config.env.terrain.file);
  policy::TrainExpertConfig identity = config;
  identity.train = {};
  h.identity_yaml = config::ToYaml(identity);
  h.complete = complete;
  h.progress = iteration;
  sim::StampMathEnvironment(h);
  return h;
}

TrainExpertSummary RunTrainExpert(const policy::TrainExpertConfig& config,
                                  const std::string& config_yaml,
                                  const TrainExpertOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Everything that can fail on bad input is loaded before training starts.
  auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config.sim));
  std::shared_ptr<const terrain::TerrainMap> terrain;
  if (config.env.terrain.file != "plane")
    terrain = std::make_shared<const terrain::TerrainMap>(
        terrain::ReadTerrainFile(config.env.terrain.file));
  std::unique_ptr<h5::Reader> resume_from;
  if (options.resume) {
    resume_from = std::make_unique<h5::Reader>(
        h5::Reader::OpenArtifact(options.out, policy::kPolicySchema, policy::kPolicySchemaVersion));
    CheckResumable(*resume_from, config);
  }

  env::LocomotionEnv environment(config.env, model, terrain, config.seed, options.num_threads);
  rl::OnPolicyRunner runner(config.ppo, environment, config.seed, options.num_threads);
  rl::TrainingSession session(LogColumns(environment.num_terrain_levels()),
                              {options.out, config.train.max_iterations, config.train.save_interval,
                               options.stop, options.quiet},
                              start);
  if (resume_from) {
    rl::ReadLearnerState(*resume_from, runner);
    environment.LoadState(*resume_from, "/env_state");
    // The per-level curriculum counts were added on 2026-12-17: a run from before resumes with
    // them unknown (NaN) for its earlier iterations.
    session.Resume(*resume_from, runner.iteration(), [](const std::string& column) {
      return column.starts_with("level_episodes_") || column.starts_with("level_falls_") ||
             column.starts_with("level_promotions_") || column.starts_with("level_demotions_");
    });
    resume_from.reset();
  }

  rl::TrainingSteps steps;
  steps.iteration = [&] { return runner.iteration(); };
  env::EnvStatistics last_statistics;
  rl::IterationStats last_iteration;
  steps.run_iteration = [&] {
    // The scales of the iteration about to run (its number in the log is iteration() + 1); a
    // function of the iteration alone, so that a resumed run continues the same schedule.
    environment.SetRewards(config.RewardsAt(runner.iteration() + 1));
    last_iteration = runner.RunIteration();
    last_statistics = environment.TakeStatistics();
    return LogRow(last_iteration, last_statistics, environment.dt_s(), config.env.num_envs,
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
                  config.train.max_iterations, row[1], it.mean_episode_return,
                  it.mean_episode_length, row[4], row[5], row[8], row[9],
                  last_statistics.num_sim_failures, it.update.mean_kl, it.update.learning_rate,
                  it.mean_action_std, it.steps_per_s);
    return std::string(line);
  };
  steps.save = [&](h5::Writer& w, bool complete) {
    WriteProvenance(w, TrainExpertHeader(config, config_yaml, complete, runner.iteration()));
    w.SetAttribute("/", "name", config.name);
    WriteConfigRecipe(w, options.recipe);
    w.SetAttribute("/", "observation_size", static_cast<int64_t>(environment.observation_size()));
    w.SetAttribute("/", "action_size", static_cast<int64_t>(environment.action_size()));
    w.SetAttribute("/", "joint_names", model->config.joint_names);
    rl::WriteLearnerState(runner, w);
    environment.SaveState(w, "/env_state");
  };
  const rl::TrainingOutcome outcome = session.Run(steps);

  TrainExpertSummary summary;
  if (!outcome.last_row.empty()) {
    summary.final_mean_reward = outcome.last_row[1];
    summary.final_terrain_level = outcome.last_row[4];
    summary.final_lin_vel_error_mps = outcome.last_row[5];
  }
  summary.interrupted = outcome.interrupted;
  summary.iterations_done = outcome.iterations_done;
  summary.wall_time_s = outcome.wall_time_s;
  return summary;
}

}  // namespace mtac::stages
