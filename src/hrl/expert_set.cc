#include "hrl/expert_set.h"

#include <set>

#include "core/config.h"
#include "core/error.h"

namespace mtac::hrl {
namespace {

// What must be equal for two experts to drive the same environment.
void CheckCompatible(const policy::LoadedPolicy& first, const policy::LoadedPolicy& other) {
  const std::string where =
      other.path.string() + ": incompatible with expert " + first.path.string() + ": ";
  if (config::ToYaml(other.config.sim) != config::ToYaml(first.config.sim))
    throw Error(where + "different robot or simulator config (sim.*)");
  if (other.observation_size != first.observation_size)
    throw Error(where + "observation size " + std::to_string(other.observation_size) + " vs " +
                std::to_string(first.observation_size));
  if (other.action_size != first.action_size)
    throw Error(where + "action size " + std::to_string(other.action_size) + " vs " +
                std::to_string(first.action_size));
  const env::ObservationConfig& a = first.config.env.observations;
  const env::ObservationConfig& b = other.config.env.observations;
  if (config::ToYaml(b.scales) != config::ToYaml(a.scales) ||
      b.clip_observations != a.clip_observations || b.measure_heights != a.measure_heights ||
      b.num_height_points() != a.num_height_points())
    throw Error(where + "different observation layout (env.observations scales, clip or heights)");
  if (other.config.env.clip_actions != first.config.env.clip_actions)
    throw Error(where + "different env.clip_actions");
}

}  // namespace

ExpertSet LoadExperts(const std::vector<std::filesystem::path>& paths) {
  if (paths.size() < 2) throw Error("experts: at least two expert policy files are needed");
  ExpertSet set;
  std::set<std::string> names;
  for (const auto& path : paths) {
    if (!std::filesystem::exists(path))
      throw Error(path.string() + ": expert policy file not found (train it with train-expert)");
    policy::LoadedPolicy policy = policy::LoadPolicy(path);
    if (!set.policies.empty()) CheckCompatible(set.policies.front(), policy);
    if (!names.insert(policy.config.name).second)
      throw Error(path.string() + ": a second expert named '" + policy.config.name + "'");
    set.names.push_back(policy.config.name);
    set.paths.push_back(path);
    set.policies.push_back(std::move(policy));
  }
  return set;
}

}  // namespace mtac::hrl
