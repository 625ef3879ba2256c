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
#include "eval/trial_judge.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "stages/policy_driver.h"
#include "stages/trial_rollout.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {
namespace {

using eval::SweepConfig;

// One trial to run: what, where, how fast.
struct TrialSpec {
  int policy = 0;            // index into config.policies
  std::string terrain_type;  // "stairs", "bumpy", "steps" or "test_map"
  double difficulty_scale = std::nan("");
  double velocity_mps = 0.0;
  int trial = 0;  // index within its cell
  int course = 0;
  std::string policy_file;
  std::string terrain_file;
  double start_y_offset_m = 0.0;
  double start_yaw_rad = 0.0;
};

struct TrialResult {
  eval::TrialOutcome outcome = eval::TrialOutcome::kRunning;
  double time_to_finish_s = std::nan("");
  double duration_s = 0.0;
  double distance_m = 0.0;
  double mean_abs_vx_error_mps = 0.0;
  double mean_abs_vy_mps = 0.0;
  double mean_abs_yaw_rate_error_rad_per_s = 0.0;
  double mean_lin_vel_error_mps = 0.0;
  std::unique_ptr<TrialRollout> rollout;
};

bool SameScale(double a, double b) { return std::abs(a - b) < 1e-9; }

// Courses of a terrain file for a type and scale (test map: all its courses).
std::vector<int> MatchingCourses(const terrain::TerrainMap& map, const std::string& type,
                                 double scale) {
  std::vector<int> out;
  for (size_t c = 0; c < map.courses.size(); ++c) {
    const terrain::Course& course = map.courses[c];
    if (course.terrain_type != type) continue;
    if (type != "test_map" && !SameScale(course.difficulty_scale, scale)) continue;
    out.push_back(static_cast<int>(c));
  }
  return out;
}

// The tile under a point, or -1.
int TileAt(const terrain::TerrainMap& map, double x_m, double y_m) {
  if (map.tiles.empty()) return -1;
  const auto& b0 = map.tiles[0].bounds_m;
  const int row = static_cast<int>(std::floor((x_m - b0[0]) / map.tile_length_m));
  const int col = static_cast<int>(std::floor((y_m - b0[2]) / map.tile_width_m));
  if (row < 0 || row >= map.num_rows || col < 0 || col >= map.num_cols) return -1;
  return row * map.num_cols + col;
}

// Builds every trial in the canonical order of the results table; starts are drawn from streams
// that do not depend on the policy, so all policies face the same starts.
std::vector<TrialSpec> PlanTrials(const SweepConfig& config,
                                  const std::map<std::string, terrain::TerrainMap>& maps) {
  std::vector<TrialSpec> trials;
  auto jitter = [&](TrialSpec& t, const char* purpose, uint64_t key) {
    Rng rng = MakeRng(config.seed, purpose, key);
    t.start_y_offset_m = rng.Uniform(-config.trial.start_jitter_y_m, config.trial.start_jitter_y_m);
    t.start_yaw_rad =
        rng.Uniform(-config.trial.start_jitter_yaw_rad, config.trial.start_jitter_yaw_rad);
  };
  const auto& rows = config.rows;
  for (const std::string& name : rows.policies) {
    const terrain::TerrainMap& row_map = maps.at(rows.terrain_file);
    const int p = config.FindPolicy(name);
    uint64_t key = 0;
    for (const std::string& type : rows.terrain_types)
      for (double scale : rows.difficulty_scales) {
        const std::vector<int> courses = MatchingCourses(row_map, type, scale);
        for (double v : rows.velocities_mps)
          for (int k = 0; k < rows.num_trials; ++k, ++key) {
            TrialSpec t;
            t.policy = p;
            t.terrain_type = type;
            t.difficulty_scale = scale;
            t.velocity_mps = v;
            t.trial = k;
            t.course = courses[k % courses.size()];
            t.policy_file = config.policies[p].FileFor(type, config.policy_suffix);
            t.terrain_file = rows.terrain_file;
            jitter(t, "row_trial_start", key);
            trials.push_back(t);
          }
      }
  }
  const auto& tm = config.test_map;
  if (!tm.policies.empty()) {
    const std::vector<int> courses = MatchingCourses(maps.at(tm.terrain_file), "test_map", 0.0);
    for (const std::string& name : tm.policies) {
      const int p = config.FindPolicy(name);
      uint64_t key = 0;
      for (double v : tm.velocities_mps)
        for (int k = 0; k < tm.num_trials; ++k, ++key) {
          TrialSpec t;
          t.policy = p;
          t.terrain_type = "test_map";
          t.velocity_mps = v;
          t.trial = k;
          t.course = courses[k % courses.size()];
          t.policy_file = config.policies[p].FileFor("", config.policy_suffix);
          t.terrain_file = tm.terrain_file;
          jitter(t, "test_map_trial_start", key);
          trials.push_back(t);
        }
    }
  }
  return trials;
}

// Runs the trials `indices` (one policy file, one terrain file) as one robot batch.
void RunGroup(const SweepConfig& config, const std::vector<TrialSpec>& specs,
              const std::vector<int>& indices, std::shared_ptr<const terrain::TerrainMap> map,
              const std::vector<std::string>& family_names, int num_threads,
              std::vector<TrialResult>& results, std::vector<std::string>& expert_names) {
  const int n = static_cast<int>(indices.size());
  const TrialSpec& first = specs[indices[0]];
  std::unique_ptr<PolicyDriver> driver = LoadPolicyDriver(first.policy_file, n);
  if (expert_names.empty()) expert_names = driver->expert_names();
  const TrainExpertConfig& low = driver->low_level_config();
  sim::SimConfig sim_config = low.sim;
  if (config.trial.terrain_surface != "policy")
    sim_config.contact.terrain_surface = config.trial.terrain_surface;
  auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(sim_config));

  // Time limits.
  const double dt_s = low.sim.dt_s * low.sim.decimation;
  std::vector<long> limit_steps(n);
  double max_limit_s = 0.0;
  for (int j = 0; j < n; ++j) {
    const TrialSpec& t = specs[indices[j]];
    const terrain::Course& c = map->courses[t.course];
    const double limit_s =
        config.trial.time_budget_factor * (c.finish_x_m - c.start_m[0]) / t.velocity_mps;
    limit_steps[j] = static_cast<long>(std::ceil(limit_s / dt_s - 1e-9));
    max_limit_s = std::max(max_limit_s, limit_steps[j] * dt_s);
  }
  env::EnvConfig env_config = env::EvaluationEnvConfig(low.env, n, max_limit_s, first.terrain_file);
  if (config.trial.heading_gain > 0.0) env_config.commands.heading_gain = config.trial.heading_gain;
  env::LocomotionEnv environment(env_config, model, map, config.seed, num_threads);
  if (std::abs(environment.dt_s() - dt_s) > 1e-12)
    throw Error(first.policy_file + ": unexpected control period");

  std::vector<eval::TrialJudge> judges;
  judges.reserve(n);
  const int stride = config.trial.rollout_stride_steps;
  for (int j = 0; j < n; ++j) {
    const TrialSpec& t = specs[indices[j]];
    const terrain::Course& c = map->courses[t.course];
    environment.SetFixedCommand(j, env::Command{t.velocity_mps, 0.0, 0.0, /*heading_rad=*/0.0},
                                /*track_heading=*/true);
    environment.SetStartPose(
        j, Eigen::Vector3d(c.start_m[0], c.start_m[1] + t.start_y_offset_m, c.start_m[2]),
        t.start_yaw_rad);
    judges.emplace_back(eval::CourseLimits{c.start_m[0], c.finish_x_m, c.y_min_m, c.y_max_m},
                        limit_steps[j], dt_s);
    TrialResult& r = results[indices[j]];
    r.rollout = std::make_unique<TrialRollout>(model->num_dofs(), model->num_feet());
    r.rollout->Reserve(limit_steps[j] / stride + 2);
  }
  environment.Reset();
  for (int j = 0; j < n; ++j) driver->ResetEpisode(j);

  const int nd = model->num_dofs();
  std::vector<float> obs(static_cast<size_t>(n) * environment.observation_size()),
      actions(static_cast<size_t>(n) * environment.action_size()), rewards(n);
  std::vector<uint8_t> dones(n), time_outs(n);
  std::vector<double> joint_pos(nd), joint_target(nd);
  std::vector<double> sum_vx(n), sum_vy(n), sum_w(n), sum_v(n);
  std::vector<long> live_steps(n);
  std::vector<env::Command> applied(n);
  int undecided = n;
  environment.GetObservations(obs);
  const double lookahead_m = config.trial.lookahead_m;
  for (long step = 1; undecided > 0; ++step) {
    // The command in `obs` (its yaw rate from the last step's heading target), before steering
    // sets the next heading target, which the environment turns into a yaw rate in Step().
    for (int j = 0; j < n; ++j) applied[j] = environment.command(j);
    if (lookahead_m > 0.0)  // steer toward the centre line
      for (int j = 0; j < n; ++j) {
        if (judges[j].decided()) continue;
        const TrialSpec& t = specs[indices[j]];
        const terrain::Course& c = map->courses[t.course];
        const double y_m = sim::p_GB_G(environment.batch().data(j)).y();
        const double heading = std::atan2(0.5 * (c.y_min_m + c.y_max_m) - y_m, lookahead_m);
        environment.SetFixedCommand(j, env::Command{t.velocity_mps, 0.0, 0.0, heading}, true);
      }
    driver->Act(environment, obs, actions);
    environment.Step(actions, {obs, rewards, dones, time_outs});
    for (int j = 0; j < n; ++j) {
      eval::TrialJudge& judge = judges[j];
      if (judge.decided()) continue;
      const sim::RobotData& d = environment.batch().data(j);
      const Eigen::Vector3d p = sim::p_GB_G(d);
      const bool ended = dones[j] != 0;
      if (!ended) {
        const Eigen::Matrix3d R = sim::q_GB(d).normalized().toRotationMatrix();
        const Eigen::Vector3d v = R.transpose() * sim::v_GB_G(d),
                              w = R.transpose() * sim::w_GB_G(d);
        const env::Command& cmd = applied[j];  // the command the policy acted on
        sum_vx[j] += std::abs(v.x() - cmd.lin_vel_x_mps);
        sum_vy[j] += std::abs(v.y());
        sum_w[j] += std::abs(w.z() - cmd.ang_vel_yaw_rad_per_s);
        sum_v[j] += std::hypot(v.x() - cmd.lin_vel_x_mps, v.y() - cmd.lin_vel_y_mps);
        ++live_steps[j];
        if ((step - 1) % stride == 0) {
          TrialSample s;
          s.t_s = static_cast<float>(step * dt_s);
          for (int a = 0; a < 3; ++a) {
            s.p_GB_G[a] = static_cast<float>(p[a]);
            s.v_GB_B[a] = static_cast<float>(v[a]);
            s.w_GB_B[a] = static_cast<float>(w[a]);
          }
          s.rpy_GB_rad[0] = static_cast<float>(std::atan2(R(2, 1), R(2, 2)));
          s.rpy_GB_rad[1] = static_cast<float>(std::asin(std::clamp(-R(2, 0), -1.0, 1.0)));
          s.rpy_GB_rad[2] = static_cast<float>(std::atan2(R(1, 0), R(0, 0)));
          s.command[0] = static_cast<float>(cmd.lin_vel_x_mps);
          s.command[1] = static_cast<float>(cmd.lin_vel_y_mps);
          s.command[2] = static_cast<float>(cmd.ang_vel_yaw_rad_per_s);
          for (int k = 0; k < nd; ++k) {
            joint_pos[k] = sim::JointPos(*model, d, k);
            joint_target[k] = d.joint_target_rad[model->dof_joint[k]];
          }
          s.joint_pos_rad = joint_pos.data();
          s.joint_target_rad = joint_target.data();
          s.foot_contact = environment.foot_contacts(j).data();
          s.active_expert = static_cast<int8_t>(driver->active_expert(j));
          const int tile = TileAt(*map, p.x(), p.y());
          if (tile >= 0) {
            const auto it =
                std::find(family_names.begin(), family_names.end(), map->tiles[tile].family);
            s.terrain_family = static_cast<int8_t>(it - family_names.begin());
          }
          results[indices[j]].rollout->Append(s);
        }
      }
      judge.Update(p.x(), p.y(), ended && !time_outs[j], environment.sim_failed(j));
      if (ended && !judge.decided())  // a time-out of the environment cannot happen before ours
        throw Error("evaluate: internal error: episode ended before the trial was judged");
      if (judge.decided()) {
        --undecided;
        driver->ResetEpisode(j);
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    TrialResult& r = results[indices[j]];
    const eval::TrialJudge& judge = judges[j];
    r.outcome = judge.outcome();
    r.duration_s = judge.duration_s();
    r.distance_m = judge.distance_m();
    if (judge.success()) r.time_to_finish_s = judge.duration_s();
    // A trial that ends in its first step has no live step to average: NaN, not 0.
    const double m = live_steps[j] > 0 ? static_cast<double>(live_steps[j])
                                       : std::numeric_limits<double>::quiet_NaN();
    r.mean_abs_vx_error_mps = sum_vx[j] / m;
    r.mean_abs_vy_mps = sum_vy[j] / m;
    r.mean_abs_yaw_rate_error_rad_per_s = sum_w[j] / m;
    r.mean_lin_vel_error_mps = sum_v[j] / m;
  }
}

template <class T, class F>
std::vector<T> Column(const std::vector<int>& order, F get) {
  std::vector<T> out;
  out.reserve(order.size());
  for (int i : order) out.push_back(get(i));
  return out;
}

bool RowsUsed(const SweepConfig& c) { return !c.rows.policies.empty() && c.rows.num_trials > 0; }
bool TestMapUsed(const SweepConfig& c) {
  return !c.test_map.policies.empty() && c.test_map.num_trials > 0;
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
  if (rows_used) {
    maps[config.rows.terrain_file] = terrain::ReadTerrainFile(config.rows.terrain_file);
    const terrain::TerrainMap& m = maps[config.rows.terrain_file];
    for (const std::string& type : config.rows.terrain_types)
      for (double s : config.rows.difficulty_scales)
        if (MatchingCourses(m, type, s).empty())
          throw Error(config.rows.terrain_file + ": no evaluation course of type '" + type +
                      "' at difficulty scale " + std::to_string(s) +
                      " (rows.terrain_types / rows.difficulty_scales)");
  }
  if (map_used) {
    if (!maps.count(config.test_map.terrain_file))
      maps[config.test_map.terrain_file] = terrain::ReadTerrainFile(config.test_map.terrain_file);
    if (MatchingCourses(maps[config.test_map.terrain_file], "test_map", 0.0).empty())
      throw Error(config.test_map.terrain_file + ": no test-map course (test_map.terrain_file)");
  }
  if (!rows_used && !map_used) throw Error("evaluate: the sweep has no trials (rows, test_map)");
  SweepConfig effective = config;
  if (!rows_used) effective.rows.policies.clear();
  if (!map_used) effective.test_map.policies.clear();
  const std::vector<TrialSpec> specs = PlanTrials(effective, maps);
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
    LoadPolicyDriver(f, 1);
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

  std::vector<TrialResult> results(specs.size());
  std::vector<std::string> expert_names;
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto tg = std::chrono::steady_clock::now();
    RunGroup(config, specs, groups[g], shared_maps.at(group_keys[g].second), family_names,
             options.num_threads, results, expert_names);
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
  auto real = [&](const char* name, double TrialResult::*member) {
    w.WriteArray(t + name, Column<double>(order, [&](int i) { return results[i].*member; }));
  };
  real("time_to_finish_s", &TrialResult::time_to_finish_s);
  real("duration_s", &TrialResult::duration_s);
  real("distance_m", &TrialResult::distance_m);
  real("mean_abs_vx_error_mps", &TrialResult::mean_abs_vx_error_mps);
  real("mean_abs_vy_mps", &TrialResult::mean_abs_vy_mps);
  real("mean_abs_yaw_rate_error_rad_per_s", &TrialResult::mean_abs_yaw_rate_error_rad_per_s);
  real("mean_lin_vel_error_mps", &TrialResult::mean_lin_vel_error_mps);
  std::vector<int64_t> offsets, lengths;
  std::vector<const TrialRollout*> rollouts;
  int64_t offset = 0;
  for (int i : order) {
    offsets.push_back(offset);
    lengths.push_back(results[i].rollout->size());
    offset += results[i].rollout->size();
    rollouts.push_back(results[i].rollout.get());
  }
  w.WriteArray(t + "rollout_offset", offsets);
  w.WriteArray(t + "rollout_length", lengths);
  // Robot layout from the first policy (all share the robot; LoadPolicyDriver checked files).
  const std::unique_ptr<PolicyDriver> any = LoadPolicyDriver(policy_files.at(0), 1);
  const sim::RobotModel model = sim::LoadRobotModel(any->low_level_config().sim);
  TrialRollout::WriteAll(w, "/rollouts", rollouts, model.num_dofs(), model.num_feet());
  const double dt_s = any->low_level_config().sim.dt_s * any->low_level_config().sim.decimation;
  w.SetAttribute("/rollouts", "dt_s", dt_s * config.trial.rollout_stride_steps);
  w.SetAttribute("/rollouts", "joint_names", model.config.joint_names);
  w.SetAttribute("/rollouts", "foot_names", model.config.foot_links);
  w.SetAttribute("/rollouts", "terrain_family_names", family_names);
  w.SetAttribute("/rollouts", "expert_names", expert_names);
  w.Commit();

  EvaluateSummary s;
  s.num_trials = static_cast<int>(specs.size());
  for (const TrialResult& r : results)
    s.num_successes += r.outcome == eval::TrialOutcome::kFinished;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace mtac::stages
