#pragma once
// The frozen experts an MTAC controller switches between, loaded from their policy files
// (schema "mtac.policy") and checked to be interchangeable: the same robot and simulator, the same
// control rate, the same observation layout and sizes. Errors name the offending file.

#include <filesystem>
#include <string>
#include <vector>

#include "policy/policy_file.h"

namespace mtac::hrl {

struct ExpertSet {
  std::vector<std::string> names;            // each policy's config name, e.g. "bumpy"
  std::vector<std::filesystem::path> paths;  // the policy files, in expert order
  std::vector<policy::LoadedPolicy> policies;
  int size() const { return static_cast<int>(policies.size()); }
  // The first expert's training config: robot, observation layout and control rate of all.
  const policy::TrainExpertConfig& low_level_config() const { return policies.front().config; }
};

// Loads every file in `paths` (at least two) and checks that each matches the first expert;
// throws mtac::Error naming the file and what differs.
ExpertSet LoadExperts(const std::vector<std::filesystem::path>& paths);

}  // namespace mtac::hrl
