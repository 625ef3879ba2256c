#include "eval/sweep_config.h"

#include <set>

namespace mtac::eval {

namespace {

void ReplaceAll(std::string& text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
}

}  // namespace

std::string SweepPolicyConfig::FileFor(const std::string& terrain_type,
                                       const std::string& suffix) const {
  std::string f = file;
  ReplaceAll(f, "{terrain}", terrain_type);
  ReplaceAll(f, "{suffix}", suffix);
  return f;
}

int SweepConfig::FindPolicy(const std::string& policy_name) const {
  for (size_t i = 0; i < policies.size(); ++i)
    if (policies[i].name == policy_name) return static_cast<int>(i);
  return -1;
}

std::string SweepConfig::Validate() const {
  std::set<std::string> names;
  for (size_t i = 0; i < policies.size(); ++i) {
    const std::string key = "policies[" + std::to_string(i) + "]";
    if (policies[i].name.empty()) return key + ".name: expected a non-empty name";
    if (policies[i].file.empty()) return key + ".file: expected a policy file";
    if (!names.insert(policies[i].name).second)
      return key + ".name: '" + policies[i].name + "' is used twice";
  }
  for (size_t i = 0; i < rows.policies.size(); ++i)
    if (FindPolicy(rows.policies[i]) < 0)
      return "rows.policies[" + std::to_string(i) + "]: '" + rows.policies[i] +
             "' is not one of the names in 'policies'";
  for (size_t i = 0; i < test_map.policies.size(); ++i) {
    const int p = FindPolicy(test_map.policies[i]);
    const std::string key = "test_map.policies[" + std::to_string(i) + "]";
    if (p < 0)
      return key + ": '" + test_map.policies[i] + "' is not one of the names in 'policies'";
    if (policies[p].per_terrain())
      return key + ": '" + test_map.policies[i] +
             "' has a per-terrain file ({terrain}); the test map needs one policy file";
  }
  auto repeated = [](const auto& list) {
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (list[i] == list[j]) return true;
    return false;
  };
  if (repeated(rows.policies)) return "rows.policies: a policy is listed twice";
  if (repeated(rows.terrain_types)) return "rows.terrain_types: a type is listed twice";
  if (repeated(rows.difficulty_scales)) return "rows.difficulty_scales: a scale is listed twice";
  if (repeated(rows.velocities_mps)) return "rows.velocities_mps: a speed is listed twice";
  if (repeated(test_map.policies)) return "test_map.policies: a policy is listed twice";
  if (repeated(test_map.velocities_mps)) return "test_map.velocities_mps: a speed is listed twice";
  if (repeated(test_map.difficulty_scales))
    return "test_map.difficulty_scales: a scale is listed twice";
  if (rows.terrain_file.empty()) return "rows.terrain_file: expected a terrain file";
  if (test_map.terrain_file.empty()) return "test_map.terrain_file: expected a terrain file";
  return "";
}

}  // namespace mtac::eval
