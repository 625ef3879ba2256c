#pragma once
// Opens a policy file for evaluate and play by its schema: one low-level policy ("mtac.policy")
// or the MTAC controller over its frozen experts ("mtac.high_policy").

#include <filesystem>
#include <memory>

#include "policy/policy_driver.h"

namespace mtac::hrl {

// A driver for a policy file, by its schema; errors name the file.
std::unique_ptr<policy::PolicyDriver> LoadPolicyDriver(const std::filesystem::path& path,
                                                       int num_robots);

}  // namespace mtac::hrl
