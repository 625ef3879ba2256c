#pragma once
// High-level policy artifacts (schema "mtac.high_policy", docs/high_level.md): the MTAC
// controller's trained high-level policy with its resolved train-high config (experts, selector,
// observation, duration bounds), the learner state at the root (rl/checkpoint.h), the trainer's
// state under /trainer_state, the training log under /log. The expert policy files are provenance
// inputs (paths and SHA-256) and are loaded from there, so a controller never runs with experts
// other than those it was trained with.

#include <filesystem>
#include <memory>
#include <string>

#include "core/provenance.h"
#include "hrl/expert_set.h"
#include "hrl/train_high_config.h"
#include "rl/actor_critic.h"

namespace mtac::hrl {

inline constexpr char kHighPolicySchema[] = "mtac.high_policy";
inline constexpr int64_t kHighPolicySchemaVersion = 1;
// 2: a decision cut by the time limit is bootstrapped with the value where it was cut.
inline constexpr int64_t kTrainHighStageVersion = 2;

struct LoadedHighPolicy {
  std::filesystem::path path;
  TrainHighConfig config;
  std::shared_ptr<const ExpertSet> experts;
  std::unique_ptr<rl::ActorCritic> model;  // the high-level actor-critic
  int observation_size = 0;                // high-level observation
  int action_size = 0;                     // high-level action
  int64_t iteration = 0;
};

// Reads a high-level policy and its experts; errors name the file: wrong schema, an expert file
// missing, changed since training (SHA-256) or incompatible.
LoadedHighPolicy LoadHighPolicy(const std::filesystem::path& path);

// The provenance header of the high-level policy this config trains (inputs: the expert files,
// then the terrain files). train.* is not part of its identity, so a finished run can be
// extended by resuming it with a larger max_iterations.
ArtifactHeader TrainHighHeader(const TrainHighConfig& config, const std::string& config_yaml,
                               bool complete, int64_t iteration);

}  // namespace mtac::hrl
