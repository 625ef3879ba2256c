#pragma once
// One terrain tile as integer height units on a pixel grid, the representation the previous work's
// generators (Isaac Gym terrain_utils, legged_gym) operate on: height = units * vertical_scale_m.
// Generating in integer units reproduces their truncations exactly.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "terrain/heightfield.h"

namespace mtac::terrain {

struct TileRaster {
  int width_px = 0;                 // pixels along world x (terrain_utils' "width")
  int length_px = 0;                // pixels along world y (terrain_utils' "length")
  double horizontal_scale_m = 0.1;  // pixel size, m
  double vertical_scale_m = 0.005;  // height unit, m
  std::vector<int32_t> units;       // (width_px * length_px), x-major

  TileRaster() = default;
  TileRaster(int width, int length, double horizontal_scale, double vertical_scale)
      : width_px(width),
        length_px(length),
        horizontal_scale_m(horizontal_scale),
        vertical_scale_m(vertical_scale),
        units(static_cast<size_t>(width) * length, 0) {}

  int32_t& at(int x, int y) { return units[static_cast<size_t>(x) * length_px + y]; }
  int32_t at(int x, int y) const { return units[static_cast<size_t>(x) * length_px + y]; }
  // Sets the half-open pixel box [x0, x1) x [y0, y1), clipped to the tile, to `value`.
  void Fill(int x0, int x1, int y0, int y1, int32_t value);
};

// The tile alone as a heightfield: vertex (x, y) at (x, y) x horizontal_scale_m from the origin,
// height units x vertical_scale_m.
Heightfield TileHeightfield(const TileRaster& tile);

}  // namespace mtac::terrain
