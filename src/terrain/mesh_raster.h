#pragma once
// The previous work's collision surface (collision_mesh.h) sampled on a finer grid: for engines
// whose height fields are piecewise linear between samples (MuJoCo), so that a stair riser, a
// vertical wall of the mesh, becomes a ramp one fine sample wide instead of one coarse cell wide.
// Each fine sample takes the height of the mesh triangle above it (the highest where a sample
// lies on a wall, so a riser stands where the mesh puts it).

#include "terrain/collision_mesh.h"
#include "terrain/heightfield.h"

namespace mtac::terrain {

// The mesh's heights on a grid of `spacing_m` from (x0_m, y0_m) over at least to (x1_m, y1_m),
// clamped to the mesh's extent. Throws mtac::Error for a spacing that is not positive or a grid
// of more than 1e8 samples.
Heightfield RasterizeCollisionMesh(const CollisionMesh& mesh, double x0_m, double y0_m, double x1_m,
                                   double y1_m, double spacing_m);

}  // namespace mtac::terrain
