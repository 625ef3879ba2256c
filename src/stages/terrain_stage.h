#pragma once
// Stage 1, `mtac terrain`: a terrain config in, a terrain artifact (and its picture) out.

#include <filesystem>
#include <optional>
#include <string>

#include "terrain/terrain_config.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {

struct TerrainStageSummary {
  int nx = 0;
  int ny = 0;
  size_t num_tiles = 0;
  size_t num_courses = 0;
  double seconds = 0.0;  // wall time of generation and writing
};

// Builds the terrain and writes `out` (atomically) and, if given, the picture. `config_yaml` is the
// resolved config recorded in the artifact.
TerrainStageSummary RunTerrainStage(const terrain::TerrainConfig& config,
                                    const std::string& config_yaml,
                                    const std::filesystem::path& out,
                                    const std::optional<std::filesystem::path>& picture);

}  // namespace mtac::stages
