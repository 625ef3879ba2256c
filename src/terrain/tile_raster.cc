#include "terrain/tile_raster.h"

#include <algorithm>

namespace mtac::terrain {

void TileRaster::Fill(int x0, int x1, int y0, int y1, int32_t value) {
  // numpy slice semantics for the non-negative bounds the generators use.
  x0 = std::clamp(x0, 0, width_px);
  x1 = std::clamp(x1, 0, width_px);
  y0 = std::clamp(y0, 0, length_px);
  y1 = std::clamp(y1, 0, length_px);
  for (int x = x0; x < x1; ++x)
    for (int y = y0; y < y1; ++y) at(x, y) = value;
}

Heightfield TileHeightfield(const TileRaster& tile) {
  Heightfield f;
  f.nx = tile.width_px;
  f.ny = tile.length_px;
  f.cell_size_m = tile.horizontal_scale_m;
  f.height_m.resize(tile.units.size());
  for (size_t k = 0; k < tile.units.size(); ++k)
    f.height_m[k] = static_cast<float>(tile.units[k] * tile.vertical_scale_m);
  return f;
}

}  // namespace mtac::terrain
