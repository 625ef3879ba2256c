#include "hrl/high_policy_file.h"

#include "core/config.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "policy/policy_file.h"
#include "policy/training_header.h"
#include "rl/checkpoint.h"
#include "rl/ppo.h"

namespace mtac::hrl {

LoadedHighPolicy LoadHighPolicy(const std::filesystem::path& path) {
  const h5::Reader reader =
      h5::Reader::OpenArtifact(path, kHighPolicySchema, kHighPolicySchemaVersion);
  LoadedHighPolicy policy;
  policy.path = path;
  policy.config = config::LoadStoredConfig<TrainHighConfig>(
      reader.GetStringAttribute("/", "config_yaml"), path.string() + ": config_yaml");
  RequireComplete(reader, "finish it first (the same train-high command resumes it)");
  std::vector<std::filesystem::path> paths;
  for (const std::string& expert : policy.config.experts) {
    if (!std::filesystem::exists(expert))
      throw Error(path.string() + ": expert policy file " + expert + " not found");
    // The expert must be the one trained with: the same published fingerprint (config, inputs,
    // iterations), whatever its time stamps.
    CheckRecordedInput(reader, expert, "retrain the high-level policy with train-high");
    paths.emplace_back(expert);
  }
  policy.experts = std::make_shared<const ExpertSet>(LoadExperts(paths));
  policy::PolicyNetwork network = policy::ReadPolicyNetwork(reader, policy.config.ppo);
  policy.model = std::move(network.model);
  policy.observation_size = network.observation_size;
  policy.action_size = network.action_size;
  policy.iteration = network.iteration;
  return policy;
}

ArtifactHeader TrainHighHeader(const TrainHighConfig& config, const std::string& config_yaml,
                               bool complete, int64_t iteration) {
  ArtifactHeader h{kHighPolicySchema,
                   kHighPolicySchemaVersion,
                   "train-high",
                   kTrainHighStageVersion,
                   config_yaml,
                   config.seed,
                   {}};
  for (const std::string& e : config.experts) h.inputs.emplace_back(e);
  for (const std::string& f : config.episodes.terrain_files)
    if (f != "plane") h.inputs.emplace_back(f);
  return policy::TrainingHeader(std::move(h), config, complete, iteration);
}

}  // namespace mtac::hrl
