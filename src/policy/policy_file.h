#pragma once
// Policy artifacts (schema "mtac.policy", docs/artifacts.md): a trained low-level policy with
// everything needed to use it (its resolved training config, hence robot, observation and action
// layout) and to resume training (learner state at the root as rl/checkpoint.h writes it, the
// environment state under /env_state, the training log under /log).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "policy/train_expert_config.h"
#include "rl/actor_critic.h"

namespace mtac::policy {

inline constexpr char kPolicySchema[] = "mtac.policy";
inline constexpr int64_t kPolicySchemaVersion = 1;
inline constexpr int64_t kTrainExpertStageVersion = 1;

// A policy loaded for inference: the config it was trained with and its networks.
struct LoadedPolicy {
  std::filesystem::path path;
  TrainExpertConfig config;
  std::unique_ptr<rl::ActorCritic> model;
  int observation_size = 0;
  int action_size = 0;
  int64_t iteration = 0;
};

// Reads a policy file; errors name the file (wrong schema, truncated, missing dataset).
LoadedPolicy LoadPolicy(const std::filesystem::path& path);

// The trained network any policy file holds (low- or high-level): its sizes (root attributes
// observation_size, action_size), the actor-critic of `ppo`'s shape with the stored parameters,
// and the iterations done.
struct PolicyNetwork {
  std::unique_ptr<rl::ActorCritic> model;
  int observation_size = 0;
  int action_size = 0;
  int64_t iteration = 0;
};
PolicyNetwork ReadPolicyNetwork(const h5::Reader& reader, const rl::PpoConfig& ppo);

// The provenance header of the policy file this config trains (inputs: the URDF, then the terrain
// file). train.* is not part of its identity, so a finished run can be extended by resuming it
// with a larger max_iterations.
ArtifactHeader TrainExpertHeader(const TrainExpertConfig& config, const std::string& config_yaml,
                                 bool complete, int64_t iteration);

}  // namespace mtac::policy
