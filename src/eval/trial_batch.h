#pragma once
// Runs a batch of evaluation trials (one policy file, one terrain file) as one robot batch:
// every robot starts on its course under a constant forward command, steered toward the course's
// centre line, and is judged after every control step (eval/trial_judge.h). A robot whose trial
// is decided is no longer simulated; the batch ends with its last trial.

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "eval/sweep_config.h"
#include "eval/trial_judge.h"
#include "eval/trial_plan.h"
#include "eval/trial_rollout.h"
#include "policy/policy_driver.h"
#include "sim/external_physics.h"
#include "terrain/terrain_file.h"

namespace mtac::eval {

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

// Runs the trials specs[indices[j]] (all of one policy file and terrain file) with `driver`, built
// for indices.size() robots from that policy file, and writes results[indices[j]]. `family_names`
// indexes the rollouts' terrain_family; `expert_names` is set from the driver when empty.
// `make_physics` is the engine of config.trial.engine (mjsim::PhysicsFactory; empty: Simbody).
// `on_progress`, when given, is called after every control step with the number of trials
// decided so far and the batch's size.
void RunTrialBatch(const eval::SweepConfig& config, const std::vector<TrialSpec>& specs,
                   const std::vector<int>& indices, policy::PolicyDriver& driver,
                   std::shared_ptr<const terrain::TerrainMap> map,
                   const std::vector<std::string>& family_names, int num_threads,
                   const sim::ExternalPhysicsFactory& make_physics,
                   std::vector<TrialResult>& results, std::vector<std::string>& expert_names,
                   const std::function<void(int decided, int total)>& on_progress = {});

}  // namespace mtac::eval
