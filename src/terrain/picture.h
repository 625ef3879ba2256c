#pragma once
// A shaded top view of a terrain artifact as PNG: elevation colours under a hill-shade, tile
// borders, and for courses the start (green) and finish (red) lines. One pixel per cell; x runs
// down the image (rows), y to the right (columns), as the height array is stored.

#include <filesystem>

#include "terrain/terrain_file.h"

namespace mtac::terrain {

// Writes atomically (PATH.tmp, then rename); throws mtac::Error naming the file on failure.
void WriteTerrainPicture(const TerrainMap& map, const std::filesystem::path& path);

}  // namespace mtac::terrain
