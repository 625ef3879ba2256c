#include "cli/terrain_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/config_options.h"
#include "core/output_lock.h"
#include "core/up_to_date.h"
#include "stages/terrain_stage.h"

namespace mtac::cli {

void AddTerrainCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::filesystem::path out;
    std::filesystem::path picture;
    bool no_picture = false;
    bool force = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "terrain",
      "Generate a heightfield terrain (curriculum, evaluation rows or test map) as HDF5");
  AddConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Output terrain file (.h5)")->required();
  command->add_option("--picture", options->picture,
                      "Shaded top-view PNG to write (default: next to --out, with .png)");
  command->add_flag("--no-picture", options->no_picture, "Do not write the picture");
  command->add_flag("--force", options->force,
                    "Regenerate even when the output is up to date (same config and version)");
  command->callback([options] {
    const auto request = MakeLoadRequest(options->config, "terrain");
    const auto config = config::Load<terrain::TerrainConfig>(request);
    const std::string yaml = config::ToYaml(config);
    if (options->config.print_config) {  // print and exit: nothing is run or written
      std::cout << yaml;
      return;
    }
    const OutputLock lock(options->out);
    std::optional<std::filesystem::path> picture;
    if (!options->no_picture)
      picture = options->picture.empty()
                    ? std::filesystem::path(options->out).replace_extension(".png")
                    : options->picture;
    if (!options->force) {
      const FreshnessCheck check = CheckFreshness(
          options->out,
          terrain::TerrainHeader(yaml, config.seed, terrain::TerrainGeneratorVersion(config)));
      if (check.freshness == Freshness::kUpToDate &&
          (!picture || std::filesystem::exists(*picture))) {
        std::printf("terrain: %s is up to date\n", options->out.c_str());
        return;
      }
    }
    const auto s = stages::RunTerrainStage(config, yaml, options->out, picture);
    std::printf("terrain: wrote %s (%s, %d x %d cells, %zu tiles, %zu courses) in %.2f s%s%s\n",
                options->out.c_str(), config.layout.c_str(), s.nx, s.ny, s.num_tiles, s.num_courses,
                s.seconds, picture ? "; picture " : "", picture ? picture->c_str() : "");
  });
}

}  // namespace mtac::cli
