#pragma once
// The evaluation file (schema "mtac.evaluation", docs/artifacts.md): the sweep's provenance, its
// policies, one row per trial in plan order under /trials, and the trials' rollouts concatenated
// in the same order under /rollouts. Also which files a sweep reads.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "eval/sweep_config.h"
#include "eval/trial_batch.h"
#include "eval/trial_plan.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::eval {

inline constexpr char kEvaluationSchema[] = "mtac.evaluation";
inline constexpr int64_t kEvaluationSchemaVersion = 1;
// 2: commands logged as observed; 3: NaN tracking errors for a trial without a live step; 4:
// independent keyed trials, `stuck`, the banded test map
inline constexpr int64_t kEvaluateStageVersion = 4;

// One shard of a sweep (`mtac evaluate --shard i/N`): every N-th trial of the plan from trial i,
// written as an evaluation file of its own schema with the plan indices of its trials, for
// `mtac merge-eval` (docs/cluster.md). A shard is not an evaluation: the report refuses it.
inline constexpr char kEvaluationShardSchema[] = "mtac.evaluation_shard";
struct ShardInfo {
  int index = 0;
  int count = 1;
  int64_t num_planned_trials = 0;   // of the whole sweep
  std::vector<int64_t> plan_index;  // of each trial written, ascending
};
// The trial indices of shard `index` of `count` among `num_planned` trials: index, index + count...
std::vector<int64_t> ShardTrials(int index, int count, int64_t num_planned);
// The header of shard `index` of `count`: the evaluation's own, with the shard schema and the
// shard in its stage name ("evaluate shard 2 of 3"), so that each shard file has its identity.
ArtifactHeader EvaluateShardHeader(const SweepConfig& config, const std::string& config_yaml,
                                   int index, int count, const std::string& engine_identity);

// Whether the sweep runs evaluation rows / the test map at all.
bool RowsUsed(const SweepConfig& c);
bool TestMapUsed(const SweepConfig& c);
// Policy files in the order of the trial plan, without repeats.
std::vector<std::string> SweepPolicyFiles(const SweepConfig& config);
// Terrain files the sweep runs on, sorted.
std::vector<std::string> SweepTerrainFiles(const SweepConfig& config);

// The provenance header of the evaluation file of `config` (inputs: its policy files, then its
// terrain files); `engine_identity` (mjsim::EngineIdentity of config.trial.engine) is appended to
// its math environment when not empty.
ArtifactHeader EvaluateHeader(const SweepConfig& config, const std::string& config_yaml,
                              const std::string& engine_identity);

// Writes the provenance, /policies, /trials and /rollouts: results[i] is the result of specs[i];
// `maps` holds the specs' terrain files; `model` the robot all policies share, `control_dt_s` its
// control period; `family_names` indexes the rollouts' terrain_family, `expert_names` their
// active_expert; `engine_identity` as EvaluateHeader's.
void WriteEvaluation(h5::Writer& w, const SweepConfig& config, const std::string& config_yaml,
                     const std::vector<TrialSpec>& specs, const std::vector<TrialResult>& results,
                     const std::map<std::string, std::shared_ptr<const terrain::TerrainMap>>& maps,
                     const sim::RobotModel& model, double control_dt_s,
                     const std::vector<std::string>& family_names,
                     const std::vector<std::string>& expert_names,
                     const std::string& engine_identity, const ShardInfo* shard = nullptr);

}  // namespace mtac::eval
