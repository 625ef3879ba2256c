#include "stages/terrain_stage.h"

#include <chrono>

#include "terrain/layouts.h"
#include "terrain/picture.h"

namespace mtac::stages {

TerrainStageSummary RunTerrainStage(const terrain::TerrainConfig& config,
                                    const std::string& config_yaml,
                                    const std::filesystem::path& out,
                                    const std::optional<std::filesystem::path>& picture) {
  const auto start = std::chrono::steady_clock::now();
  const terrain::TerrainMap map = terrain::BuildTerrain(config);
  terrain::WriteTerrainFile(out, map, config_yaml, config.seed,
                            terrain::TerrainGeneratorVersion(config));
  if (picture) terrain::WriteTerrainPicture(map, *picture);
  TerrainStageSummary s;
  s.nx = map.heightfield.nx;
  s.ny = map.heightfield.ny;
  s.num_tiles = map.tiles.size();
  s.num_courses = map.courses.size();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace mtac::stages
