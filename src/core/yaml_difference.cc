#include "core/yaml_difference.h"

#include <yaml-cpp/yaml.h>

namespace mtac {
namespace {

std::string Show(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(absent)";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

bool Differ(const YAML::Node& a, const YAML::Node& b, const std::string& path, YamlDifference& d) {
  const auto found = [&](const std::string& at, const YAML::Node& x, const YAML::Node& y) {
    d = {at.empty() ? "(document)" : at, Show(x), Show(y)};
    return true;
  };
  if (a.Type() != b.Type()) return found(path, a, b);
  if (a.IsScalar()) return a.Scalar() != b.Scalar() && found(path, a, b);
  if (a.IsSequence()) {
    const size_t n = std::max(a.size(), b.size());
    for (size_t i = 0; i < n; ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (i >= a.size() || i >= b.size())
        return found(at, i < a.size() ? a[i] : YAML::Node(), i < b.size() ? b[i] : YAML::Node());
      if (Differ(a[i], b[i], at, d)) return true;
    }
    return false;
  }
  if (a.IsMap()) {
    for (const auto& entry : a) {
      const std::string key = entry.first.Scalar();
      const YAML::Node other = b[key];
      if (!other.IsDefined()) return found(Join(path, key), entry.second, YAML::Node());
      if (Differ(entry.second, other, Join(path, key), d)) return true;
    }
    for (const auto& entry : b) {
      const std::string key = entry.first.Scalar();
      if (!a[key].IsDefined()) return found(Join(path, key), YAML::Node(), entry.second);
    }
  }
  return false;
}

}  // namespace

YamlDifference FirstYamlDifference(const std::string& a, const std::string& b) {
  YamlDifference d;
  Differ(YAML::Load(a), YAML::Load(b), "", d);
  return d;
}

}  // namespace mtac
