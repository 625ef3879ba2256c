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

}  // namespace mtac::terrain
