#pragma once
// The first difference between two YAML documents, as a key path and the two values, for error
// messages such as "cannot resume: env.rewards.scales.torques is -1 here, -2.5e-05 in the file".

#include <string>

namespace mtac {

struct YamlDifference {
  std::string path;  // "env.rewards.scales.torques", "reward_schedule[1].scale"; "" for none
  std::string a;     // the value in the first document, "(absent)" when it has no such key
  std::string b;     // the same for the second
};

// Compares `a` and `b` (YAML text) key by key in the order of `a`, then keys only in `b`.
YamlDifference FirstYamlDifference(const std::string& a, const std::string& b);

}  // namespace mtac
