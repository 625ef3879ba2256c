#include "stages/merge_eval_stage.h"

#include <algorithm>
#include <memory>
#include <string>

#include "core/config.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "eval/evaluation_file.h"
#include "eval/trial_batch.h"
#include "eval/trial_judge.h"
#include "eval/trial_rollout.h"
#include "hrl/load_policy_driver.h"
#include "sim/robot_model.h"
#include "stages/evaluate_stage.h"

namespace mtac::stages {
namespace {

struct Shard {
  std::filesystem::path path;
  Provenance provenance;
  std::string math_environment;
  int64_t index = 0, count = 0, num_planned = 0;
  std::vector<int64_t> plan_index;
};

eval::TrialOutcome ParseOutcome(const std::string& name, const std::filesystem::path& path) {
  using eval::TrialOutcome;
  for (TrialOutcome o : {TrialOutcome::kRunning, TrialOutcome::kFinished, TrialOutcome::kFell,
                         TrialOutcome::kTimedOut, TrialOutcome::kLeftCourse,
                         TrialOutcome::kSimFailure, TrialOutcome::kStuck})
    if (name == eval::OutcomeName(o)) return o;
  throw Error(path.string() + ": /trials/outcome: unknown outcome '" + name + "'");
}

}  // namespace

int64_t RunMergeEval(const MergeEvalOptions& options) {
  ThrowUnless(!options.shards.empty(), "merge-eval: expected at least one shard file (--in)");
  // Every shard is read and checked against the first before anything is written.
  std::vector<Shard> shards;
  for (const auto& path : options.shards) {
    const h5::Reader r = h5::Reader::OpenArtifact(path, eval::kEvaluationShardSchema,
                                                  eval::kEvaluationSchemaVersion);
    Shard s;
    s.path = path;
    s.provenance = ReadProvenance(r);
    if (r.HasAttribute("/", "math_environment"))
      s.math_environment = r.GetStringAttribute("/", "math_environment");
    s.index = r.GetIntAttribute("/", "shard_index");
    s.count = r.GetIntAttribute("/", "shard_count");
    s.num_planned = r.GetIntAttribute("/", "num_planned_trials");
    s.plan_index = r.ReadArray<int64_t>("/trials/plan_index").data;
    shards.push_back(std::move(s));
  }
  const Shard& first = shards.front();
  const auto n = static_cast<int64_t>(shards.size());
  std::vector<int> by_index(n, -1);
  for (size_t k = 0; k < shards.size(); ++k) {
    const Shard& s = shards[k];
    const std::string name = s.path.string() + ": ";
    const auto same = [&](bool equal, const std::string& what) {
      ThrowUnless(equal, name + "a shard of another sweep than " + first.path.string() + " (" +
                             what + " differs)");
    };
    same(s.provenance.config_yaml == first.provenance.config_yaml, "config_yaml");
    same(s.provenance.seed == first.provenance.seed, "seed");
    same(s.provenance.input_paths == first.provenance.input_paths, "input_paths");
    same(s.provenance.input_fingerprints == first.provenance.input_fingerprints, "inputs");
    same(s.provenance.stage_version == first.provenance.stage_version, "stage version");
    same(s.math_environment == first.math_environment, "math libraries");
    same(s.num_planned == first.num_planned, "num_planned_trials");
    ThrowUnless(s.count == n, name + "shard " + std::to_string(s.index) + " of " +
                                  std::to_string(s.count) + ", but " + std::to_string(n) +
                                  " shard files were given");
    ThrowUnless(s.index >= 0 && s.index < n && by_index[s.index] < 0,
                name + "shard index " + std::to_string(s.index) + " is out of range or repeated");
    by_index[s.index] = static_cast<int>(k);
    ThrowUnless(s.plan_index == eval::ShardTrials(static_cast<int>(s.index),
                                                  static_cast<int>(s.count), s.num_planned),
                name + "/trials/plan_index is not shard " + std::to_string(s.index) + " of " +
                    std::to_string(s.count) + "'s trials");
  }
  // The inputs must be the ones the shards ran on.
  for (size_t i = 0; i < first.provenance.input_paths.size(); ++i) {
    const std::string& input = first.provenance.input_paths[i];
    ThrowUnless(std::filesystem::exists(input),
                first.path.string() + ": its input " + input + " does not exist");
    if (i < first.provenance.input_fingerprints.size())
      ThrowUnless(InputFingerprint(input) == first.provenance.input_fingerprints[i],
                  first.path.string() + ": its input " + input +
                      " has changed since the shards ran; evaluate them again");
  }

  const auto config = config::LoadStoredConfig<eval::SweepConfig>(
      first.provenance.config_yaml, first.path.string() + " (config_yaml)");
  const SweepPlan plan = PlanSweep(config);
  ThrowUnless(static_cast<int64_t>(plan.specs.size()) == first.num_planned,
              first.path.string() + ": the sweep now plans " + std::to_string(plan.specs.size()) +
                  " trials, the shards " + std::to_string(first.num_planned));

  std::vector<eval::TrialResult> results(plan.specs.size());
  std::vector<std::string> family_names, expert_names;
  const std::unique_ptr<policy::PolicyDriver> any =
      hrl::LoadPolicyDriver(eval::SweepPolicyFiles(config).at(0), 1);
  const policy::TrainExpertConfig& low = any->low_level_config();
  const sim::RobotModel model = sim::LoadRobotModel(low.sim);
  for (int index = 0; index < n; ++index) {
    const Shard& s = shards[by_index[index]];
    const h5::Reader r(s.path);
    const std::string name = s.path.string() + ": ";
    const auto policy = r.ReadArray<int32_t>("/trials/policy").data;
    const auto trial = r.ReadArray<int32_t>("/trials/trial").data;
    const auto course = r.ReadArray<int32_t>("/trials/course").data;
    const auto outcome = r.ReadStrings("/trials/outcome");
    const auto offsets = r.ReadArray<int64_t>("/trials/rollout_offset").data;
    const auto lengths = r.ReadArray<int64_t>("/trials/rollout_length").data;
    const size_t m = s.plan_index.size();
    ThrowUnless(policy.size() == m && trial.size() == m && course.size() == m &&
                    outcome.size() == m && offsets.size() == m && lengths.size() == m,
                name + "/trials datasets do not have one row per plan_index entry");
    auto rollouts = eval::TrialRollout::ReadAll(r, "/rollouts", offsets, lengths, model.num_dofs(),
                                                model.num_feet(), model.num_bodies());
    const auto column = [&](const char* dataset) {
      const auto v = r.ReadArray<double>(std::string("/trials/") + dataset).data;
      ThrowUnless(v.size() == m,
                  name + "/trials/" + dataset + ": expected " + std::to_string(m) + " rows");
      return v;
    };
    const auto time_to_finish = column("time_to_finish_s"), duration = column("duration_s"),
               distance = column("distance_m"), vx = column("mean_abs_vx_error_mps"),
               vy = column("mean_abs_vy_mps"), yaw = column("mean_abs_yaw_rate_error_rad_per_s"),
               lin = column("mean_lin_vel_error_mps");
    for (size_t j = 0; j < m; ++j) {
      const eval::TrialSpec& spec = plan.specs[s.plan_index[j]];
      ThrowUnless(policy[j] == spec.policy && trial[j] == spec.trial && course[j] == spec.course,
                  name + "row " + std::to_string(j) + " is not trial " +
                      std::to_string(s.plan_index[j]) + " of the sweep's plan");
      eval::TrialResult& res = results[s.plan_index[j]];
      res.outcome = ParseOutcome(outcome[j], s.path);
      res.time_to_finish_s = time_to_finish[j];
      res.duration_s = duration[j];
      res.distance_m = distance[j];
      res.mean_abs_vx_error_mps = vx[j];
      res.mean_abs_vy_mps = vy[j];
      res.mean_abs_yaw_rate_error_rad_per_s = yaw[j];
      res.mean_lin_vel_error_mps = lin[j];
      res.rollout = std::move(rollouts[j]);
    }
    const auto families = r.GetStringsAttribute("/rollouts", "terrain_family_names");
    if (index == 0) family_names = families;
    ThrowUnless(families == family_names, name + "other terrain families than shard 0");
    // The first shard (in shard order) with an MTAC controller names the experts, as the first
    // such batch does in a single run; all such shards name the same.
    const auto experts = r.GetStringsAttribute("/rollouts", "expert_names");
    if (expert_names.empty()) expert_names = experts;
    ThrowUnless(experts.empty() || experts == expert_names,
                name + "other expert names than the shards before it");
  }

  h5::Writer w(options.out);
  eval::WriteEvaluation(w, config, first.provenance.config_yaml, plan.specs, results, plan.maps,
                        model, low.sim.dt_s * low.sim.decimation, family_names, expert_names,
                        SweepEngineIdentity(config));
  w.Commit();
  return static_cast<int64_t>(plan.specs.size());
}

}  // namespace mtac::stages
