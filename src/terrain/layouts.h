#pragma once
// The terrain layouts: (a) curricula (expert and generalist), (c) evaluation rows and (d) test
// maps, each composed of tiles on one heightfield with a flat border.

#include "terrain/terrain_config.h"
#include "terrain/terrain_file.h"

namespace mtac::terrain {

// The most heightfield cells a terrain may have (1 GiB of heights; the largest map mtac's configs
// make has about 6 million): BuildTerrain refuses more before allocating.
inline constexpr double kMaxHeightfieldCells = 268435456.0;

// Builds the terrain the config describes (config.layout selects the layout). Deterministic in
// config.seed: tile (row, col) uses the stream MakeRng(seed, "terrain", index) of its own index,
// so one tile's content never depends on another's.
TerrainMap BuildTerrain(const TerrainConfig& config);

// The family of each column under legged_gym's rule: c = col / num_cols + 0.001 against the
// cumulative proportions.
std::vector<std::string> CurriculumColumnFamilies(const CurriculumConfig& curriculum);

}  // namespace mtac::terrain
