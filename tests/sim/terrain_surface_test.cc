// Sphere contact against the slope-corrected mesh (sim/terrain_surface.h): risers are vertical
// walls touched by the closest point, treads are flat up to the wall, and neither depends on the
// raster's cell size.
#include <catch2/catch.hpp>

#include "sim/terrain_surface.h"
#include "sim_test_util.h"
#include "terrain/generators.h"
#include "terrain/tile_raster.h"

namespace mtac::sim {
namespace {

ContactConfig Surface(const std::string& kind) {
  ContactConfig c;
  c.terrain_surface = kind;
  return c;
}

constexpr double kTread = 0.15f;  // the float height as stored

// The step field and its trimesh surface, shared by the geometry cases.
struct StepSurface {
  terrain::Heightfield field = test::StepField();
  TerrainSurface surface{field, Surface("trimesh"), 0.1};
  SphereContacts out;
};

// A touch with normal n and penetration pen_m, both within tol.
void CheckTouch(const SurfaceContact& touch, const Vec3& n, double pen_m, double tol = 1e-9) {
  CHECK((touch.normal_G - n).norm() < tol);
  CHECK(touch.penetration_m == Approx(pen_m).margin(tol));
}

TEST_CASE_METHOD(StepSurface, "terrain surface: a sphere against a riser gets a horizontal normal",
                 "[sim]") {
  // From the lower tread, 2 cm from the wall, 8 cm above the ground: only the riser is near.
  REQUIRE(surface.Touch(Vec3(0.98, 1.05, 0.08), 0.03, out) == 1);
  CheckTouch(out[0], Vec3(-1, 0, 0), 0.01);
  // The bilinear surface is a 0.1 m ramp there: the centre is under it, pushed up.
  const TerrainSurface bilinear(field, Surface("bilinear"), 0.1);
  REQUIRE(bilinear.Touch(Vec3(0.98, 1.05, 0.08), 0.03, out) == 1);
  CHECK(out[0].normal_G.z() > 0.5);
}

TEST_CASE_METHOD(StepSurface,
                 "terrain surface: over the edge the normal points from the edge to the centre",
                 "[sim]") {
  REQUIRE(surface.Touch(Vec3(0.99, 1.05, kTread + 0.01), 0.03, out) == 1);
  CheckTouch(out[0], Vec3(-1, 0, 1).normalized(), 0.03 - 0.01 * std::sqrt(2.0), 1e-6);
}

TEST_CASE_METHOD(StepSurface, "terrain surface: treads are flat up to the wall (no ramp)",
                 "[sim]") {
  // 5 cm before the riser on the lower tread (the middle of the bilinear ramp) and 2 cm behind
  // the edge on the upper tread: supported at tread height with a vertical normal.
  for (const auto& [x, ground] : {std::pair{0.95, 0.0}, std::pair{1.02, kTread}}) {
    REQUIRE(surface.Touch(Vec3(x, 1.05, ground + 0.025), 0.03, out) == 1);
    CheckTouch(out[0], Vec3::UnitZ(), 0.005);
  }
  // Bilinear at x = 0.95: halfway up the ramp, 7.5 cm higher.
  const TerrainSurface bilinear(field, Surface("bilinear"), 0.1);
  REQUIRE(bilinear.Touch(Vec3(0.95, 1.05, 0.025), 0.03, out) == 1);
  CHECK(out[0].penetration_m > 0.05);
}

TEST_CASE_METHOD(StepSurface,
                 "terrain surface: a sphere in the inner corner touches the tread and the riser",
                 "[sim]") {
  REQUIRE(surface.Touch(Vec3(0.98, 1.05, 0.02), 0.03, out) == 2);
  bool tread = false, riser = false;
  for (int k = 0; k < 2; ++k) {
    CHECK(out[k].penetration_m == Approx(0.01).margin(1e-9));
    tread |= out[k].normal_G.z() == Approx(1.0).margin(1e-9);
    riser |= out[k].normal_G.x() == Approx(-1.0).margin(1e-9);
  }
  CHECK(tread);
  CHECK(riser);
}

TEST_CASE_METHOD(StepSurface,
                 "terrain surface: a centre under the surface is pushed out, not through",
                 "[sim]") {
  // 1 cm inside the riser, 10 cm below the upper tread: back out to the lower side (-x), with the
  // penetration radius + distance.
  REQUIRE(surface.Touch(Vec3(1.01, 1.05, 0.05), 0.03, out) == 1);
  CheckTouch(out[0], Vec3(-1, 0, 0), 0.04);
  // 1 cm under the upper tread, 5 cm from the riser: up.
  REQUIRE(surface.Touch(Vec3(1.05, 1.05, kTread - 0.01), 0.03, out) == 1);
  CheckTouch(out[0], Vec3::UnitZ(), 0.04);
  // Deeper than the radius, far from any wall: straight up, radius + depth.
  REQUIRE(surface.Touch(Vec3(1.5, 1.05, kTread - 0.10), 0.03, out) == 1);
  CheckTouch(out[0], Vec3::UnitZ(), 0.13);
  // Far above: nothing.
  CHECK(surface.Touch(Vec3(1.5, 1.05, 0.5), 0.03, out) == 0);
}

// The previous work's stair pyramid (0.14 m steps, 0.30 m treads) rasterised at `cell_m`.
terrain::Heightfield Pyramid(double cell_m) {
  const int n = static_cast<int>(std::lround(8.0 / cell_m));
  terrain::TileRaster tile(n, n, cell_m, 0.005);
  terrain::PyramidStairs(tile, 0.31, 0.14, 1.0);
  return terrain::TileHeightfield(tile);
}

TEST_CASE("terrain surface: the contact does not depend on the raster's cell size", "[sim]") {
  // Ring 1 rises at x = 0.3 m at both sizes (3 and 6 pixels of 0.1 and 0.05 m).
  const auto coarse = Pyramid(0.1), fine = Pyramid(0.05);
  const TerrainSurface a(coarse, Surface("trimesh"), 0.1), b(fine, Surface("trimesh"), 0.1);
  const TerrainSurface a_bilinear(coarse, Surface("bilinear"), 0.1),
      b_bilinear(fine, Surface("bilinear"), 0.1);
  SphereContacts ca, cb;
  const double tread = static_cast<float>(0.14);
  // On ring 1's tread, 3 cm behind its front edge; against ring 1's riser from the ground; on the
  // ground 4 cm before the riser.
  for (const Vec3& c :
       {Vec3(0.33, 4.02, tread + 0.02), Vec3(0.28, 4.02, 0.07), Vec3(0.26, 4.02, 0.02)}) {
    const int na = a.Touch(c, 0.03, ca), nb = b.Touch(c, 0.03, cb);
    REQUIRE(na == 1);
    REQUIRE(nb == na);
    CHECK(ca[0].penetration_m == Approx(cb[0].penetration_m).margin(1e-9));
    CHECK((ca[0].normal_G - cb[0].normal_G).norm() < 1e-9);
  }
  // The bilinear surface does depend on it: 4 cm before the riser it is a ramp at 0.1 m cells and
  // flat ground at 0.05 m.
  const Vec3 c(0.26, 4.02, 0.02);
  REQUIRE(a_bilinear.Touch(c, 0.03, ca) == 1);
  REQUIRE(b_bilinear.Touch(c, 0.03, cb) == 1);
  CHECK(ca[0].penetration_m - cb[0].penetration_m > 0.02);
}

}  // namespace
}  // namespace mtac::sim
