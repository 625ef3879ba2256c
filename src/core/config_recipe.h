#pragma once
// How a stage's config was composed on the command line (--profile, then --set overrides),
// recorded in its output as the attributes `profile` and `config_overrides` so that reports can
// name the profile instead of guessing it. Not part of the fingerprint: the resolved config is.

#include <optional>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac {

struct ConfigRecipe {
  std::string profile;                 // as given to --profile; "" for none
  std::vector<std::string> overrides;  // the --set arguments, key.path=value, in order
};

void WriteConfigRecipe(h5::Writer& writer, const ConfigRecipe& recipe);

// nullopt for a file written before recipes were recorded; throws mtac::Error for a malformed one.
std::optional<ConfigRecipe> ReadConfigRecipe(const h5::Reader& reader);

// "quick", "quick, --set train.max_iterations=2000", "none".
std::string DescribeConfigRecipe(const ConfigRecipe& recipe);

}  // namespace mtac
