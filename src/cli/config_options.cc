#include "cli/config_options.h"

namespace mtac::cli {

void AddConfigOptions(CLI::App& command, ConfigOptions& options) {
  command.add_option("--config", options.config_path, "Experiment YAML file of this stage")
      ->required();
  command.add_option(
      "--profile", options.profile,
      "Profile applied before the config: a name in configs/profiles/ (smoke, quick, "
      "paper) or a YAML file path");
  command
      .add_option("--set", options.sets,
                  "Override one key after all files: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  command.add_flag("--print-config", options.print_config,
                   "Print the fully resolved config as YAML and exit (runs nothing)");
}

config::LoadRequest MakeLoadRequest(const ConfigOptions& options,
                                    const std::string& profile_section) {
  config::LoadRequest request;
  request.config_path = options.config_path;
  request.sets = options.sets;
  request.profile_section = profile_section;
  if (!options.profile.empty()) {
    const bool is_path = options.profile.find('/') != std::string::npos ||
                         options.profile.ends_with(".yaml") || options.profile.ends_with(".yml");
    request.profile_path =
        is_path ? std::filesystem::path(options.profile)
                : std::filesystem::path("configs/profiles") / (options.profile + ".yaml");
  }
  return request;
}

}  // namespace mtac::cli
