#pragma once
// The options every stage subcommand shares for its configuration: --config, --profile, --set and
// --print-config.

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/config.h"

namespace mtac::cli {

struct ConfigOptions {
  std::filesystem::path config_path;
  std::string profile;            // a name in configs/profiles/ or a path to a YAML file
  std::vector<std::string> sets;  // key.path=value
  bool print_config = false;
};

void AddConfigOptions(CLI::App& command, ConfigOptions& options);

// The load request for a stage whose section in profile files is `profile_section`.
config::LoadRequest MakeLoadRequest(const ConfigOptions& options,
                                    const std::string& profile_section);

}  // namespace mtac::cli
