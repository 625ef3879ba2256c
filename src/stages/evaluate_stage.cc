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
#include "eval/trial_batch.h"
#include "eval/trial_judge.h"
#include "eval/trial_plan.h"
#include "hrl/load_policy_driver.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {
namespace {

using eval::SweepConfig;

template <class T, class F>
std::vector<T> Column(const std::vector<int>& order, F get) {
  std::vector<T> out;
  out.reserve(order.size());
  for (int i : order) out.push_back(get(i));
  return out;
}

bool RowsUsed(const SweepConfig& c) { return !c.rows.policies.empty() && c.rows.num_trials > 0; }
bool TestMapUsed(const SweepConfig& c) {
  return !c.test_map.policies.empty() &&
         (c.test_map.num_trials > 0 ||
          (c.test_map.num_trials_per_band > 0 && !c.test_map.difficulty_scales.empty()));
}

// Policy files in the order of the trial plan, without repeats.
std::vector<std::string> PolicyFilesOf(const SweepConfig& config) {
  std::vector<std::string> files;
  auto add = [&](const std::string& f) {
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  if (RowsUsed(config))
    for (const std::string& name : config.rows.policies)
      for (const std::string& type : config.rows.terrain_types)
        add(config.policies[config.FindPolicy(name)].FileFor(type, config.policy_suffix));
  if (TestMapUsed(config))
    for (const std::string& name : config.test_map.policies)
      add(config.policies[config.FindPolicy(name)].FileFor("", config.policy_suffix));
  return files;
}

std::vector<std::string> TerrainFilesOf(const SweepConfig& config) {
  std::set<std::string> files;
  if (RowsUsed(config)) files.insert(config.rows.terrain_file);
  if (TestMapUsed(config)) files.insert(config.test_map.terrain_file);
  return {files.begin(), files.end()};
}

}  // namespace

ArtifactHeader EvaluateHeader(const SweepConfig& config, const std::string& config_yaml) {
  std::vector<std::filesystem::path> inputs;
  for (const std::string& f : PolicyFilesOf(config)) inputs.push_back(f);
  for (const std::string& f : TerrainFilesOf(config)) inputs.push_back(f);
  ArtifactHeader h{kEvaluationSchema,
                   kEvaluationSchemaVersion,
                   "evaluate",
                   kEvaluateStageVersion,
                   config_yaml,
                   config.seed,
                   inputs};
  sim::StampMathEnvironment(h);
  return h;
}

EvaluateSummary RunEvaluate(const SweepConfig& config, const std::string& config_yaml,
                            const EvaluateOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  // Terrain files and their courses.
  std::map<std::string, terrain::TerrainMap> maps;
  const bool rows_used = RowsUsed(config);
  const bool map_used = TestMapUsed(config);
  if (rows_used)
    maps[config.rows.terrain_file] = terrain::ReadTerrainFile(config.rows.terrain_file);
  if (map_used && !maps.count(config.test_map.terrain_file))
    maps[config.test_map.terrain_file] = terrain::ReadTerrainFile(config.test_map.terrain_file);
  SweepConfig effective = config;
  if (!rows_used) effective.rows.policies.clear();
  if (!map_used) effective.test_map.policies.clear();
  const std::vector<eval::TrialSpec> specs =
      eval::PlanTrials(effective, maps);  // checks the courses
  if (specs.empty())
    throw Error(
        "evaluate: the sweep plans no trials (rows.terrain_types, "
        "rows.difficulty_scales, rows.velocities_mps or test_map.velocities_mps is empty)");

  // Every policy file loads (schema, sizes, experts) before any trial runs.
  const std::vector<std::string> policy_files = PolicyFilesOf(config);
  for (const std::string& f : policy_files) {
    if (!std::filesystem::exists(f))
      throw Error("evaluate: policy file " + f + " does not exist (policies.file)");
    {
      const h5::Reader reader(f);
      if (reader.HasAttribute("/", "complete") && reader.GetIntAttribute("/", "complete") != 1)
        throw Error("evaluate: policy file " + f +
                    " is an unfinished training run; finish it (the same train command resumes "
                    "it) before evaluating");
    }
    hrl::LoadPolicyDriver(f, 1);
  }
  std::vector<std::string> family_names;
  {
    std::set<std::string> families;
    for (const auto& [path, map] : maps)
      for (const terrain::Tile& tile : map.tiles) families.insert(tile.family);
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
  std::map<std::string, std::shared_ptr<const terrain::TerrainMap>> shared_maps;
  for (auto& [path, map] : maps)
    shared_maps[path] = std::make_shared<const terrain::TerrainMap>(std::move(map));

  std::vector<eval::TrialResult> results(specs.size());
  std::vector<std::string> expert_names;
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto tg = std::chrono::steady_clock::now();
    const std::unique_ptr<policy::PolicyDriver> driver =
        hrl::LoadPolicyDriver(group_keys[g].first, static_cast<int>(groups[g].size()));
    eval::RunTrialBatch(config, specs, groups[g], *driver, shared_maps.at(group_keys[g].second),
                        family_names, options.num_threads, results, expert_names);
    if (!options.quiet) {
      int ok = 0;
      for (int i : groups[g]) ok += results[i].outcome == eval::TrialOutcome::kFinished;
      std::printf("evaluate: %s on %s: %d/%zu trials finished (%.1f s)\n",
                  group_keys[g].first.c_str(), group_keys[g].second.c_str(), ok, groups[g].size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - tg).count());
      std::fflush(stdout);
    }
  }

  // The file: per-trial table in plan order, rollouts concatenated in the same order.
  std::vector<int> order(specs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  h5::Writer w(options.out);
  WriteProvenance(w, EvaluateHeader(config, config_yaml));
  w.SetAttribute("/", "name", config.name);
  std::vector<std::string> names, labels, patterns;
  for (const auto& p : config.policies) {
    names.push_back(p.name);
    labels.push_back(p.label.empty() ? p.name : p.label);
    patterns.push_back(p.file);
  }
  w.WriteStrings("/policies/name", names);
  w.WriteStrings("/policies/label", labels);
  w.WriteStrings("/policies/file_pattern", patterns);
  const std::string t = "/trials/";
  w.WriteArray(t + "policy", Column<int32_t>(order, [&](int i) { return specs[i].policy; }));
  w.WriteStrings(t + "terrain_type",
                 Column<std::string>(order, [&](int i) { return specs[i].terrain_type; }));
  w.WriteArray(t + "difficulty_scale",
               Column<double>(order, [&](int i) { return specs[i].difficulty_scale; }));
  w.WriteArray(t + "velocity_mps",
               Column<double>(order, [&](int i) { return specs[i].velocity_mps; }));
  w.WriteArray(t + "trial", Column<int32_t>(order, [&](int i) { return specs[i].trial; }));
  w.WriteArray(t + "course", Column<int32_t>(order, [&](int i) { return specs[i].course; }));
  w.WriteStrings(t + "course_name", Column<std::string>(order, [&](int i) {
                   return shared_maps.at(specs[i].terrain_file)->courses[specs[i].course].name;
                 }));
  w.WriteStrings(t + "policy_file",
                 Column<std::string>(order, [&](int i) { return specs[i].policy_file; }));
  w.WriteArray(t + "start_y_offset_m",
               Column<double>(order, [&](int i) { return specs[i].start_y_offset_m; }));
  w.WriteArray(t + "start_yaw_rad",
               Column<double>(order, [&](int i) { return specs[i].start_yaw_rad; }));
  w.WriteArray(t + "success", Column<uint8_t>(order, [&](int i) {
                 return static_cast<uint8_t>(results[i].outcome == eval::TrialOutcome::kFinished);
               }));
  w.WriteStrings(t + "outcome", Column<std::string>(order, [&](int i) {
                   return std::string(eval::OutcomeName(results[i].outcome));
                 }));
  auto real = [&](const char* name, double eval::TrialResult::*member) {
    w.WriteArray(t + name, Column<double>(order, [&](int i) { return results[i].*member; }));
  };
  real("time_to_finish_s", &eval::TrialResult::time_to_finish_s);
  real("duration_s", &eval::TrialResult::duration_s);
  real("distance_m", &eval::TrialResult::distance_m);
  real("mean_abs_vx_error_mps", &eval::TrialResult::mean_abs_vx_error_mps);
  real("mean_abs_vy_mps", &eval::TrialResult::mean_abs_vy_mps);
  real("mean_abs_yaw_rate_error_rad_per_s", &eval::TrialResult::mean_abs_yaw_rate_error_rad_per_s);
  real("mean_lin_vel_error_mps", &eval::TrialResult::mean_lin_vel_error_mps);
  std::vector<int64_t> offsets, lengths;
  std::vector<const eval::TrialRollout*> rollouts;
  int64_t offset = 0;
  for (int i : order) {
    offsets.push_back(offset);
    lengths.push_back(results[i].rollout->size());
    offset += results[i].rollout->size();
    rollouts.push_back(results[i].rollout.get());
  }
  w.WriteArray(t + "rollout_offset", offsets);
  w.WriteArray(t + "rollout_length", lengths);
  // Robot layout from the first policy (all share the robot; hrl::LoadPolicyDriver checked files).
  const std::unique_ptr<policy::PolicyDriver> any = hrl::LoadPolicyDriver(policy_files.at(0), 1);
  const sim::RobotModel model = sim::LoadRobotModel(any->low_level_config().sim);
  eval::TrialRollout::WriteAll(w, "/rollouts", rollouts, model.num_dofs(), model.num_feet());
  const double dt_s = any->low_level_config().sim.dt_s * any->low_level_config().sim.decimation;
  w.SetAttribute("/rollouts", "dt_s", dt_s * config.trial.rollout_stride_steps);
  w.SetAttribute("/rollouts", "joint_names", model.config.joint_names);
  w.SetAttribute("/rollouts", "foot_names", model.config.foot_links);
  w.SetAttribute("/rollouts", "terrain_family_names", family_names);
  w.SetAttribute("/rollouts", "expert_names", expert_names);
  w.Commit();

  EvaluateSummary s;
  s.num_trials = static_cast<int>(specs.size());
  for (const eval::TrialResult& r : results)
    s.num_successes += r.outcome == eval::TrialOutcome::kFinished;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace mtac::stages
