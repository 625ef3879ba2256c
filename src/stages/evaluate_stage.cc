#include "stages/evaluate_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "core/rng.h"
#include "env/evaluation_config.h"
#include "env/locomotion_env.h"
#include "eval/evaluation_file.h"
#include "eval/trial_batch.h"
#include "eval/trial_judge.h"
#include "eval/trial_plan.h"
#include "hrl/load_policy_driver.h"
#include "mjsim/engine.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {

SweepPlan PlanSweep(const eval::SweepConfig& config) {
  std::map<std::string, terrain::TerrainMap> maps;
  const bool rows_used = eval::RowsUsed(config);
  const bool map_used = eval::TestMapUsed(config);
  if (rows_used)
    maps[config.rows.terrain_file] = terrain::ReadTerrainFile(config.rows.terrain_file);
  if (map_used && !maps.count(config.test_map.terrain_file))
    maps[config.test_map.terrain_file] = terrain::ReadTerrainFile(config.test_map.terrain_file);
  eval::SweepConfig effective = config;
  if (!rows_used) effective.rows.policies.clear();
  if (!map_used) effective.test_map.policies.clear();
  SweepPlan plan;
  plan.specs = eval::PlanTrials(effective, maps);  // checks the courses
  if (plan.specs.empty())
    throw Error(
        "evaluate: the sweep plans no trials (rows.terrain_types, "
        "rows.difficulty_scales, rows.velocities_mps or test_map.velocities_mps is empty)");
  for (auto& [path, map] : maps)
    plan.maps[path] = std::make_shared<const terrain::TerrainMap>(std::move(map));
  return plan;
}

EvaluateSummary RunEvaluate(const eval::SweepConfig& config, const std::string& config_yaml,
                            const EvaluateOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepPlan plan = PlanSweep(config);
  const bool sharded = options.shard_count > 1;
  eval::ShardInfo shard;
  shard.index = options.shard_index;
  shard.count = options.shard_count;
  shard.num_planned_trials = static_cast<int64_t>(plan.specs.size());
  shard.plan_index =
      eval::ShardTrials(options.shard_index, options.shard_count, shard.num_planned_trials);
  if (shard.plan_index.empty())
    throw Error("evaluate: shard " + std::to_string(shard.index) + "/" +
                std::to_string(shard.count) + " has no trials: the sweep plans only " +
                std::to_string(shard.num_planned_trials));
  std::vector<eval::TrialSpec> specs;
  if (sharded)
    for (int64_t i : shard.plan_index) specs.push_back(plan.specs[i]);
  else
    specs = std::move(plan.specs);
  const auto& shared_maps = plan.maps;

  // Every policy file loads (schema, sizes, experts) before any trial runs.
  const std::vector<std::string> policy_files = eval::SweepPolicyFiles(config);
  for (const std::string& f : policy_files) {
    if (!std::filesystem::exists(f))
      throw Error("evaluate: policy file " + f + " does not exist (policies.file)");
    hrl::LoadPolicyDriver(f, 1);
  }
  std::vector<std::string> family_names;
  {
    std::set<std::string> families;
    for (const auto& [path, map] : shared_maps)
      for (const terrain::Tile& tile : map->tiles) families.insert(tile.family);
    family_names.assign(families.begin(), families.end());
  }

  // Groups: one robot batch per (policy file, terrain file), in order of first appearance.
  std::vector<std::pair<std::string, std::string>> group_keys;
  std::vector<std::vector<int>> groups;
  for (size_t i = 0; i < specs.size(); ++i) {
    const std::pair<std::string, std::string> key{specs[i].policy_file, specs[i].terrain_file};
    auto it = std::find(group_keys.begin(), group_keys.end(), key);
    if (it == group_keys.end()) {
      group_keys.push_back(key);
      groups.emplace_back();
      it = group_keys.end() - 1;
    }
    groups[it - group_keys.begin()].push_back(static_cast<int>(i));
  }

  // The engine (mjsim/engine.h). MuJoCo collides true capsules unless the sweep asks for sampled
  // spheres explicitly (a policy's own legacy method does not: the MuJoCo re-runs have always
  // used capsules).
  mjsim::MujocoPhysicsOptions mujoco;
  mujoco.spacing_m = config.trial.mujoco_hfield_spacing_m;
  mujoco.sampled_spheres = config.trial.contact_method.capsules == "sampled_spheres";
  const sim::ExternalPhysicsFactory make_physics =
      mjsim::PhysicsFactory(mjsim::ParseEngine(config.trial.engine, "trial.engine"), mujoco);

  std::vector<eval::TrialResult> results(specs.size());
  std::vector<std::string> expert_names;
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto tg = std::chrono::steady_clock::now();
    const std::unique_ptr<policy::PolicyDriver> driver =
        hrl::LoadPolicyDriver(group_keys[g].first, static_cast<int>(groups[g].size()));
    // A line at least every 30 s while a batch runs (a MuJoCo batch takes minutes).
    auto last_line = tg;
    const auto progress = [&](int decided, int total) {
      const auto now = std::chrono::steady_clock::now();
      if (options.quiet || now - last_line < std::chrono::seconds(30)) return;
      last_line = now;
      std::printf("evaluate: %s on %s: %d/%d trials decided (%.0f s)\n",
                  group_keys[g].first.c_str(), group_keys[g].second.c_str(), decided, total,
                  std::chrono::duration<double>(now - tg).count());
      std::fflush(stdout);
    };
    eval::RunTrialBatch(config, specs, groups[g], *driver, shared_maps.at(group_keys[g].second),
                        family_names, options.num_threads, make_physics, results, expert_names,
                        progress);
    if (!options.quiet) {
      int ok = 0;
      for (int i : groups[g]) ok += results[i].outcome == eval::TrialOutcome::kFinished;
      std::printf("evaluate: %s on %s: %d/%zu trials finished (%.1f s)\n",
                  group_keys[g].first.c_str(), group_keys[g].second.c_str(), ok, groups[g].size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - tg).count());
      std::fflush(stdout);
    }
  }

  // The file. The robot layout from the first policy (all share the robot; every file loaded
  // above).
  const std::unique_ptr<policy::PolicyDriver> any = hrl::LoadPolicyDriver(policy_files.at(0), 1);
  const policy::TrainExpertConfig& low = any->low_level_config();
  const sim::RobotModel model = sim::LoadRobotModel(low.sim);
  h5::Writer w(options.out);
  eval::WriteEvaluation(w, config, config_yaml, specs, results, shared_maps, model,
                        low.sim.dt_s * low.sim.decimation, family_names, expert_names,
                        SweepEngineIdentity(config), sharded ? &shard : nullptr);
  w.Commit();

  EvaluateSummary s;
  s.num_trials = static_cast<int>(specs.size());
  for (const eval::TrialResult& r : results)
    s.num_successes += r.outcome == eval::TrialOutcome::kFinished;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

std::string SweepEngineIdentity(const eval::SweepConfig& config) {
  return mjsim::EngineIdentity(mjsim::ParseEngine(config.trial.engine, "trial.engine"));
}

}  // namespace mtac::stages
