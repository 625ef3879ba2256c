#include "core/config_recipe.h"

#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace mtac {

void WriteConfigRecipe(h5::Writer& writer, const ConfigRecipe& recipe) {
  writer.SetAttribute("/", "profile", recipe.profile);
  // A YAML flow sequence of strings: any override text survives, and "[]" stands for none (HDF5
  // attributes cannot be empty arrays).
  YAML::Emitter out;
  out << YAML::Flow << YAML::BeginSeq;
  for (const std::string& o : recipe.overrides) out << YAML::DoubleQuoted << o;
  out << YAML::EndSeq;
  writer.SetAttribute("/", "config_overrides", std::string(out.c_str()));
}

std::optional<ConfigRecipe> ReadConfigRecipe(const h5::Reader& reader) {
  if (!reader.HasAttribute("/", "profile") || !reader.HasAttribute("/", "config_overrides"))
    return std::nullopt;
  ConfigRecipe recipe;
  recipe.profile = reader.GetStringAttribute("/", "profile");
  try {
    const YAML::Node overrides = YAML::Load(reader.GetStringAttribute("/", "config_overrides"));
    if (!overrides.IsSequence()) throw YAML::Exception(YAML::Mark(), "not a sequence");
    for (const auto& o : overrides) recipe.overrides.push_back(o.as<std::string>());
  } catch (const YAML::Exception&) {
    throw Error(reader.path().string() +
                ": attribute config_overrides: expected a YAML sequence of strings");
  }
  return recipe;
}

std::string DescribeConfigRecipe(const ConfigRecipe& recipe) {
  std::string s = recipe.profile.empty() ? "none" : recipe.profile;
  for (const std::string& o : recipe.overrides) s += ", --set " + o;
  return s;
}

}  // namespace mtac
