#include "stages/policy_file.h"

#include "core/hdf5_file.h"
#include "env/observations.h"
#include "rl/checkpoint.h"
#include "rl/ppo.h"

namespace mtac::stages {

LoadedPolicy LoadPolicy(const std::filesystem::path& path) {
  const h5::Reader reader = h5::Reader::OpenArtifact(path, kPolicySchema, kPolicySchemaVersion);
  LoadedPolicy policy;
  policy.path = path;
  policy.config = config::LoadFromText<TrainExpertConfig>(
      reader.GetStringAttribute("/", "config_yaml"), path.string() + ": config_yaml");
  policy.observation_size = static_cast<int>(reader.GetIntAttribute("/", "observation_size"));
  policy.action_size = static_cast<int>(reader.GetIntAttribute("/", "action_size"));
  policy.model = std::make_unique<rl::ActorCritic>(
      rl::MakeActorCriticShape(policy.config.ppo, policy.observation_size, policy.action_size));
  rl::ReadPolicyParameters(reader, *policy.model);
  policy.iteration = reader.ReadScalar<int64_t>("/progress/iteration");
  return policy;
}

}  // namespace mtac::stages
