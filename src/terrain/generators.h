#pragma once
// Tile generators with the semantics of Isaac Gym's terrain_utils and legged_gym's own gap and pit
// (docs/previous_work.md, section 1.4), including their integer truncations. Lengths are in
// meters and heights in meters; each converts to pixels and height units exactly as the original
// does (int(value / scale), truncating toward zero). Random draws use the given Rng.

#include "core/rng.h"
#include "terrain/tile_raster.h"

namespace mtac::terrain {

// Bilinear "tent" pyramid of peak slope * (h/v) * width/2 units, clipped to the height at the
// platform corner so the centre is a flat plateau (slope > 0) or pit floor (slope < 0). Adds.
void PyramidSloped(TileRaster& tile, double slope, double platform_size_m);

// I.i.d. heights from {min, min+step, ..., max} on a coarse grid of downsampled_scale_m spacing,
// bilinearly upsampled, rounded half to even, added to the tile.
void RandomUniform(TileRaster& tile, Rng& rng, double min_height_m, double max_height_m,
                   double step_m, double downsampled_scale_m);

// Concentric square rings, step_width_m wide, each step_height_m above the last (negative:
// below), while the square side exceeds platform_size_m. Sets.
void PyramidStairs(TileRaster& tile, double step_width_m, double step_height_m,
                   double platform_size_m);

// num_rects rectangles of sides drawn from range(min_size, max_size, 4 px) at corners on a 4 px
// lattice, each set to one of {-h, floor(-h/2), floor(h/2), h}; then the central platform is 0.
void DiscreteObstacles(TileRaster& tile, Rng& rng, double max_height_m, double min_size_m,
                       double max_size_m, int num_rects, double platform_size_m);

// Rows of square stones separated by holes of depth_m, each row with a random start offset; stone
// heights from range(-max-1, max) units; central platform 0.
void SteppingStones(TileRaster& tile, Rng& rng, double stone_size_m, double stone_distance_m,
                    double max_height_m, double platform_size_m, double depth_m);

// legged_gym's gap: a square ring of depth -1000 units around a kept central square.
void Gap(TileRaster& tile, double gap_size_m, double platform_size_m);

// legged_gym's pit: the central square of platform_size_m lowered by depth_m.
void Pit(TileRaster& tile, double depth_m, double platform_size_m);

}  // namespace mtac::terrain
