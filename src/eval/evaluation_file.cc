#include "eval/evaluation_file.h"

#include <algorithm>
#include <set>

#include "eval/trial_judge.h"
#include "eval/trial_rollout.h"
#include "sim/math_environment.h"

namespace mtac::eval {
namespace {

template <class T, class F>
std::vector<T> Column(const std::vector<int>& order, F get) {
  std::vector<T> out;
  out.reserve(order.size());
  for (int i : order) out.push_back(get(i));
  return out;
}

}  // namespace

bool RowsUsed(const SweepConfig& c) { return !c.rows.policies.empty() && c.rows.num_trials > 0; }
bool TestMapUsed(const SweepConfig& c) {
  return !c.test_map.policies.empty() &&
         (c.test_map.num_trials > 0 ||
          (c.test_map.num_trials_per_band > 0 && !c.test_map.difficulty_scales.empty()));
}

// Policy files in the order of the trial plan, without repeats.
std::vector<std::string> SweepPolicyFiles(const SweepConfig& config) {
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

std::vector<std::string> SweepTerrainFiles(const SweepConfig& config) {
  std::set<std::string> files;
  if (RowsUsed(config)) files.insert(config.rows.terrain_file);
  if (TestMapUsed(config)) files.insert(config.test_map.terrain_file);
  return {files.begin(), files.end()};
}

ArtifactHeader EvaluateHeader(const SweepConfig& config, const std::string& config_yaml,
                              const std::string& engine_identity) {
  std::vector<std::filesystem::path> inputs;
  for (const std::string& f : SweepPolicyFiles(config)) inputs.push_back(f);
  for (const std::string& f : SweepTerrainFiles(config)) inputs.push_back(f);
  ArtifactHeader h{kEvaluationSchema,
                   kEvaluationSchemaVersion,
                   "evaluate",
                   kEvaluateStageVersion,
                   config_yaml,
                   config.seed,
                   inputs};
  sim::StampMathEnvironment(h);
  if (!engine_identity.empty()) h.math_environment.append("\n").append(engine_identity);
  return h;
}

std::vector<int64_t> ShardTrials(int index, int count, int64_t num_planned) {
  ThrowUnless(count >= 1 && index >= 0 && index < count,
              "evaluate: shard " + std::to_string(index) + "/" + std::to_string(count) +
                  ": expected i/N with 0 <= i < N");
  std::vector<int64_t> trials;
  for (int64_t i = index; i < num_planned; i += count) trials.push_back(i);
  return trials;
}

ArtifactHeader EvaluateShardHeader(const SweepConfig& config, const std::string& config_yaml,
                                   int index, int count, const std::string& engine_identity) {
  ArtifactHeader h = EvaluateHeader(config, config_yaml, engine_identity);
  h.schema = kEvaluationShardSchema;
  h.stage = "evaluate shard " + std::to_string(index) + " of " + std::to_string(count);
  return h;
}

void WriteEvaluation(h5::Writer& w, const SweepConfig& config, const std::string& config_yaml,
                     const std::vector<TrialSpec>& specs, const std::vector<TrialResult>& results,
                     const std::map<std::string, std::shared_ptr<const terrain::TerrainMap>>& maps,
                     const sim::RobotModel& model, double control_dt_s,
                     const std::vector<std::string>& family_names,
                     const std::vector<std::string>& expert_names,
                     const std::string& engine_identity, const ShardInfo* shard) {
  // The file: per-trial table in plan order, rollouts concatenated in the same order.
  std::vector<int> order(specs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  WriteProvenance(w, shard ? EvaluateShardHeader(config, config_yaml, shard->index, shard->count,
                                                 engine_identity)
                           : EvaluateHeader(config, config_yaml, engine_identity));
  w.SetAttribute("/", "name", config.name);
  if (shard) {
    ThrowUnless(shard->plan_index.size() == specs.size(),
                "evaluate: internal error: shard plan indices do not match its trials");
    w.SetAttribute("/", "shard_index", static_cast<int64_t>(shard->index));
    w.SetAttribute("/", "shard_count", static_cast<int64_t>(shard->count));
    w.SetAttribute("/", "num_planned_trials", shard->num_planned_trials);
    w.WriteArray("/trials/plan_index", shard->plan_index);
  }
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
                   return maps.at(specs[i].terrain_file)->courses[specs[i].course].name;
                 }));
  w.WriteStrings(t + "policy_file",
                 Column<std::string>(order, [&](int i) { return specs[i].policy_file; }));
  w.WriteArray(t + "start_y_offset_m",
               Column<double>(order, [&](int i) { return specs[i].start_y_offset_m; }));
  w.WriteArray(t + "start_yaw_rad",
               Column<double>(order, [&](int i) { return specs[i].start_yaw_rad; }));
  w.WriteArray(t + "success", Column<uint8_t>(order, [&](int i) {
                 return static_cast<uint8_t>(results[i].outcome == TrialOutcome::kFinished);
               }));
  w.WriteStrings(t + "outcome", Column<std::string>(order, [&](int i) {
                   return std::string(OutcomeName(results[i].outcome));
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
  TrialRollout::WriteAll(w, "/rollouts", rollouts, model.num_dofs(), model.num_feet(),
                         model.num_bodies());
  w.SetAttribute("/rollouts", "dt_s", control_dt_s * config.trial.rollout_stride_steps);
  w.SetAttribute("/rollouts", "joint_names", model.config.joint_names);
  w.SetAttribute("/rollouts", "foot_names", model.config.foot_links);
  std::vector<std::string> body_names;
  for (const auto& body : model.description.bodies) body_names.push_back(body.name);
  w.SetAttribute("/rollouts", "body_names", body_names);
  w.SetAttribute("/rollouts", "terrain_family_names", family_names);
  w.SetAttribute("/rollouts", "expert_names", expert_names);
}

}  // namespace mtac::eval
