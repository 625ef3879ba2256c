// legged_gym's slope-corrected triangle mesh (terrain/collision_mesh.h), checked by hand against
// the rule of convert_heightfield_to_trimesh on a stair tile (docs/previous_work.md, "Collision
// mesh").
#include <catch2/catch.hpp>

#include "terrain/collision_mesh.h"
#include "terrain/generators.h"
#include "terrain/tile_raster.h"

namespace mtac::terrain {
namespace {

std::pair<int, int> Shift(const CollisionMesh& mesh, int ix, int iy) {
  return {mesh.shift_x[mesh.index(ix, iy)], mesh.shift_y[mesh.index(ix, iy)]};
}

TEST_CASE("collision mesh: a stair tile at d = 0.5 moves the lower vertices of each riser",
          "[terrain]") {
  // 0.05 + 0.18 * 0.5 = 0.14 m steps (28 units > 15), 3 px treads: ring 1 is [3, 77) x [3, 77).
  TileRaster tile(80, 80, 0.1, 0.005);
  PyramidStairs(tile, 0.31, 0.14, 1.0);
  REQUIRE(tile.at(3, 40) == 28);
  REQUIRE(tile.at(2, 40) == 0);
  const Heightfield field = TileHeightfield(tile);
  const CollisionMesh mesh = BuildCollisionMesh(field, 0.75, 0.1);
  // Riser cell, low side at -x: (2, 40) is 28 units below (3, 40) and below its diagonal (3, 41),
  // so it moves +x, and +y too (move_y is 0, so the corner move applies): onto x = 0.3.
  CHECK(Shift(mesh, 2, 40) == std::pair{1, 1});
  // Its upper neighbour and a tread vertex stay.
  CHECK(Shift(mesh, 3, 40) == std::pair{0, 0});
  CHECK(Shift(mesh, 4, 40) == std::pair{0, 0});
  CHECK(Shift(mesh, 5, 40) == std::pair{1, 1});  // below ring 2 ([6, 74), 56 units)
  CHECK(Shift(mesh, 1, 40) == std::pair{0, 0});
  // The far riser (high side at -x): (77, 40) moves -x, and -y by its diagonal (76, 39).
  CHECK(Shift(mesh, 77, 40) == std::pair{-1, -1});
  // A riser along x (low side at -y): (40, 2) moves +y, and +x by the corner.
  CHECK(Shift(mesh, 40, 2) == std::pair{1, 1});
  // Diagonal corners: (2, 2) sees only (3, 3) higher; (77, 77) only (76, 76).
  CHECK(Shift(mesh, 2, 2) == std::pair{1, 1});
  CHECK(Shift(mesh, 77, 77) == std::pair{-1, -1});
  // (2, 76): +x neighbour higher, diagonal (3, 77) outside the ring: x only.
  CHECK(Shift(mesh, 2, 76) == std::pair{1, 0});
  // The moved vertex lies on the riser's plane x = 0.3 with the lower tread's height: a wall.
  double p[3];
  mesh.Vertex(2, 40, p);
  CHECK(p[0] == Approx(0.3).margin(1e-12));
  CHECK(p[1] == Approx(4.1).margin(1e-12));
  CHECK(p[2] == 0.0);
  mesh.Vertex(3, 40, p);
  CHECK(p[0] == Approx(0.3).margin(1e-12));
  CHECK(p[2] == Approx(0.14).margin(1e-6));
}

TEST_CASE("collision mesh: jumps up to the threshold are left as slopes", "[terrain]") {
  // A smooth slope of 0.5 (5 cm per 0.1 m cell) and jumps of exactly 15 units: no vertex moves.
  for (int jump_units : {10, 15}) {
    TileRaster tile(20, 10, 0.1, 0.005);
    for (int x = 0; x < 20; ++x)
      for (int y = 0; y < 10; ++y) tile.at(x, y) = jump_units * x;
    const CollisionMesh mesh = BuildCollisionMesh(TileHeightfield(tile), 0.75, 0.1);
    for (size_t k = 0; k < mesh.shift_x.size(); ++k) {
      CHECK(mesh.shift_x[k] == 0);
      CHECK(mesh.shift_y[k] == 0);
    }
  }
  // 16 units (8 cm per cell) exceed 0.75 x 0.1 m: every vertex but the last moves +x (and +y
  // where its diagonal neighbour exists and is higher).
  TileRaster tile(20, 10, 0.1, 0.005);
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 10; ++y) tile.at(x, y) = 16 * x;
  const Heightfield field = TileHeightfield(tile);
  const CollisionMesh mesh = BuildCollisionMesh(field, 0.75, 0.1);
  CHECK(Shift(mesh, 0, 0) == std::pair{1, 1});
  CHECK(Shift(mesh, 0, 9) == std::pair{1, 0});
  CHECK(Shift(mesh, 19, 5) == std::pair{0, 0});
}

TEST_CASE("collision mesh: the height bound covers every vertex within reach", "[terrain]") {
  TileRaster tile(30, 30, 0.1, 0.005);
  tile.at(20, 20) = 100;  // a 0.5 m spike
  const Heightfield field = TileHeightfield(tile);
  const CollisionMesh mesh = BuildCollisionMesh(field, 0.75, 0.1);
  REQUIRE(mesh.reach_cells == 3);
  CHECK(mesh.height_bound_m[mesh.index(17, 23)] == Approx(0.5));
  CHECK(mesh.height_bound_m[mesh.index(16, 20)] == 0.0f);
  CHECK(mesh.height_bound_m[mesh.index(20, 24)] == 0.0f);
}

}  // namespace
}  // namespace mtac::terrain
