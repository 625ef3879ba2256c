#include "policy/policy_file.h"

#include <yaml-cpp/yaml.h>

#include "core/config.h"
#include "core/hdf5_file.h"
#include "env/observations.h"
#include "policy/training_header.h"
#include "rl/checkpoint.h"
#include "rl/ppo.h"

namespace mtac::policy {

LoadedPolicy LoadPolicy(const std::filesystem::path& path) {
  const h5::Reader reader = h5::Reader::OpenArtifact(path, kPolicySchema, kPolicySchemaVersion);
  RequireComplete(reader, "finish it first (the same train-expert command resumes it)");
  LoadedPolicy policy;
  policy.path = path;
  const std::string config_yaml = reader.GetStringAttribute("/", "config_yaml");
  policy.config =
      config::LoadStoredConfig<TrainExpertConfig>(config_yaml, path.string() + ": config_yaml");
  // A policy trained before contact.terrain_surface existed knew only the bilinear surface: it is
  // played and evaluated there (docs/simulation.md, "Terrain surface").
  const YAML::Node root = YAML::Load(config_yaml);
  const YAML::Node sim = root["sim"];
  const YAML::Node contact = sim ? sim["contact"] : YAML::Node();
  if (!(contact && contact["terrain_surface"]))
    policy.config.sim.contact.terrain_surface = "bilinear";
  PolicyNetwork network = ReadPolicyNetwork(reader, policy.config.ppo);
  policy.model = std::move(network.model);
  policy.observation_size = network.observation_size;
  policy.action_size = network.action_size;
  policy.iteration = network.iteration;
  return policy;
}

PolicyNetwork ReadPolicyNetwork(const h5::Reader& reader, const rl::PpoConfig& ppo) {
  PolicyNetwork network;
  network.observation_size = static_cast<int>(reader.GetIntAttribute("/", "observation_size"));
  network.action_size = static_cast<int>(reader.GetIntAttribute("/", "action_size"));
  network.model = std::make_unique<rl::ActorCritic>(
      rl::MakeActorCriticShape(ppo, network.observation_size, network.action_size));
  rl::ReadPolicyParameters(reader, *network.model);
  network.iteration = reader.ReadScalar<int64_t>("/progress/iteration");
  return network;
}

ArtifactHeader TrainExpertHeader(const TrainExpertConfig& config, const std::string& config_yaml,
                                 bool complete, int64_t iteration) {
  ArtifactHeader h{kPolicySchema,
                   kPolicySchemaVersion,
                   "train-expert",
                   kTrainExpertStageVersion,
                   config_yaml,
                   config.seed,
                   {}};
  h.inputs.push_back(config.sim.urdf);
  if (config.env.terrain.file != "plane") h.inputs.push_back(config.env.terrain.file);
  return TrainingHeader(std::move(h), config, complete, iteration);
}

}  // namespace mtac::policy
