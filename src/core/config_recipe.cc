#include "core/config_recipe.h"

namespace mtac {

void WriteConfigRecipe(h5::Writer& writer, const ConfigRecipe& recipe) {
  writer.SetAttribute("/", "profile", recipe.profile);
  // One override per line (an empty string for none: HDF5 attributes cannot be empty arrays).
  std::string overrides;
  for (const std::string& o : recipe.overrides) overrides += (overrides.empty() ? "" : "\n") + o;
  writer.SetAttribute("/", "config_overrides", overrides);
}

std::optional<ConfigRecipe> ReadConfigRecipe(const h5::Reader& reader) {
  if (!reader.HasAttribute("/", "profile") || !reader.HasAttribute("/", "config_overrides"))
    return std::nullopt;
  ConfigRecipe recipe;
  recipe.profile = reader.GetStringAttribute("/", "profile");
  const std::string overrides = reader.GetStringAttribute("/", "config_overrides");
  size_t begin = 0;
  while (begin < overrides.size()) {
    const size_t end = std::min(overrides.find('\n', begin), overrides.size());
    recipe.overrides.push_back(overrides.substr(begin, end - begin));
    begin = end + 1;
  }
  return recipe;
}

std::string DescribeConfigRecipe(const ConfigRecipe& recipe) {
  std::string s = recipe.profile.empty() ? "none" : recipe.profile;
  for (const std::string& o : recipe.overrides) s += ", --set " + o;
  return s;
}

}  // namespace mtac
