// The collision mesh sampled on a finer grid (terrain/mesh_raster.h): exact on planes, and a
// stair riser, a vertical wall of the mesh, stays one fine sample wide where the mesh puts it.
#include <catch2/catch.hpp>

#include <cmath>

#include "heightfield_test_util.h"
#include "terrain/collision_mesh.h"
#include "terrain/generators.h"
#include "terrain/mesh_raster.h"
#include "terrain/tile_raster.h"

namespace mtac::terrain {
namespace {

TEST_CASE("mesh raster: a gentle plane is sampled exactly at any spacing", "[terrain]") {
  // 21 x 11 vertices at 0.1 m: x in [-1, 1], y in [-0.5, 0.5].
  const Heightfield f = testing::MakeField(
      21, 11, 0.1, [](double x, double y) { return 0.25 + 0.125 * x - 0.0625 * y; });
  const CollisionMesh mesh = BuildCollisionMesh(f, 0.75, 0.1);
  const Heightfield fine = RasterizeCollisionMesh(mesh, -0.95, -0.45, 0.93, 0.41, 0.013);
  CHECK(fine.origin_x_m == -0.95);
  CHECK(fine.nx == 145);  // floor(1.88 / 0.013) + 1
  for (int ix = 0; ix < fine.nx; ix += 7)
    for (int iy = 0; iy < fine.ny; iy += 5) {
      const double x = fine.origin_x_m + ix * 0.013, y = fine.origin_y_m + iy * 0.013;
      CHECK(fine.at(ix, iy) == Approx(0.25 + 0.125 * x - 0.0625 * y).margin(1e-6));
    }
}

TEST_CASE("mesh raster: a stair riser stays one fine sample wide where the mesh puts it",
          "[terrain]") {
  // legged_gym's pyramid stairs at 0.14 m steps, 0.3 m treads: ring 1 starts at x = 0.3 m of the
  // tile; the mesh moves the riser's lower vertex onto it (collision_mesh_test), so the wall is at
  // x = 0.3 exactly, not the 0.2-0.3 ramp of the bilinear surface.
  TileRaster tile(80, 80, 0.1, 0.005);
  PyramidStairs(tile, 0.31, 0.14, 1.0);
  const Heightfield field = TileHeightfield(tile);
  const CollisionMesh mesh = BuildCollisionMesh(field, 0.75, 0.1);
  const double spacing = 0.005, y = 4.0;
  const Heightfield fine = RasterizeCollisionMesh(mesh, 0.0, y, 1.0, y + 0.1, spacing);
  int between = 0;
  for (int ix = 0; ix < fine.nx; ++ix) {
    const double x = ix * spacing, z = fine.at(ix, 0);
    if (x < 0.3 - 1e-9) CHECK(z == Approx(0.0).margin(1e-6));
    if (x > 0.3 + 1e-9 && x < 0.6 - 1e-9) CHECK(z == Approx(0.14).margin(1e-6));
    between += z > 1e-6 && z < 0.14 - 1e-6;
  }
  CHECK(between == 0);  // the wall has no width: heights jump from tread to tread
  CHECK(fine.at(60, 0) == Approx(0.14).margin(1e-6));  // x = 0.3: on the wall, the upper step
}

}  // namespace
}  // namespace mtac::terrain
