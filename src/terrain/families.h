#pragma once
// Builds one tile of a named family at a difficulty, as legged_gym's make_terrain does.

#include <string>

#include "core/rng.h"
#include "terrain/family_params.h"
#include "terrain/tile_raster.h"

namespace mtac::terrain {

// Fills `tile` (starting from all zeros) with `family` at difficulty d; returns the effective
// parameters as "key=value ..." text (SI units) for the tile table.
std::string GenerateTile(const std::string& family, double difficulty, const FamilyParams& params,
                         Rng& rng, TileRaster& tile);

}  // namespace mtac::terrain
