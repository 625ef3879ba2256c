// The robot against vertical risers of the trimesh surface (sim/terrain_surface.h): no tunnelling
// when shoved into a wall, flat treads up to the riser, and a drop onto a stair edge that settles.
#include <catch2/catch.hpp>

#include "sim/initial_state.h"
#include "sim/terrain_surface.h"
#include "sim_test_util.h"
#include "terrain/generators.h"
#include "terrain/tile_raster.h"

namespace mtac::sim {
namespace {

// Flat ground with a block of `height_m` for x >= wall_x_m (0.1 m cells; wall_x on a vertex).
terrain::Heightfield Riser(double wall_x_m, double height_m) {
  return test::MakeField(81, 41, 0.1,
                         [=](double x, double) { return x > wall_x_m - 0.05 ? height_m : 0.0; });
}

// LF foot centre x relative to the base at the settled default pose on flat ground.
double FrontFootOffset() {
  const auto model = test::AnymalModel();
  const auto flat = test::FlatField();
  RobotBatch batch(model, &flat, 1, 1);
  batch.StepPhysics(static_cast<int>(1.0 / model->config.dt_s));
  return batch.data(0).p_GF_G[0].x() - p_GB_G(batch.data(0)).x();
}

TEST_CASE("a robot shoved into a riser at 1.75 m/s does not tunnel into it", "[sim]") {
  const auto model = test::AnymalModel();
  const double wall_x = 0.6, block = 0.3;
  const auto field = Riser(wall_x, block);
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(wall_x - 0.03 - FrontFootOffset() - 0.05, 0, 0.56);  // 5 cm short of the wall
  batch.SetInitialState(0, s);
  batch.StepPhysics(static_cast<int>(0.5 / model->config.dt_s));  // stand
  double deepest_m = -1.0;         // how far a foot centre got past the wall plane inside the block
  for (int k = 0; k < 100; ++k) {  // 2 s, shoved again at every control step
    batch.SetBaseHorizontalVelocity(0, 1.75, 0.0);
    batch.Step();
    for (const Vec3& p : batch.data(0).p_GF_G)
      if (p.z() < block) deepest_m = std::max(deepest_m, p.x() - wall_x);
  }
  for (double v : batch.data(0).q) REQUIRE(std::isfinite(v));
  CHECK(deepest_m < -0.01);  // foot spheres (3 cm) compress by at most 2 cm, centres stay out
  CHECK(deepest_m > -0.05);  // and they did reach the wall
}

TEST_CASE("standing on a tread with the front feet 3 cm from a riser holds the height", "[sim]") {
  const double wall_x = 0.6, riser = 0.15;
  const double base_x = wall_x - 0.03 - 0.03 - FrontFootOffset();  // feet 3 cm from the wall
  auto stand = [&](const std::string& surface, const terrain::Heightfield& field) {
    SimConfig config;
    config.contact.terrain_surface = surface;
    if (surface == "bilinear") config.contact.method.capsules = "sampled_spheres";
    const auto model = test::AnymalModel(config);
    RobotBatch batch(model, &field, 1, 1);
    InitialState s;
    s.p_GB_G = Vec3(base_x, 0, 0.56);
    batch.SetInitialState(0, s);
    batch.StepPhysics(static_cast<int>(2.0 / model->config.dt_s));
    return batch.data(0);
  };
  const RobotData flat = stand("trimesh", test::FlatField());
  const RobotData near = stand("trimesh", Riser(wall_x, riser));
  CHECK(p_GB_G(near).z() == Approx(p_GB_G(flat).z()).margin(0.002));
  CHECK(std::abs(p_GB_G(near).x() - base_x) < 0.01);
  for (int f : {0, 2}) CHECK(near.p_GF_G[f].z() == Approx(flat.p_GF_G[f].z()).margin(0.002));
  // On the bilinear surface the same feet land on the riser's 56 degree ramp and slide off it.
  const RobotData ramp = stand("bilinear", Riser(wall_x, riser));
  CHECK(std::abs(ramp.p_GF_G[0].x() - near.p_GF_G[0].x()) > 0.02);
}

TEST_CASE("a robot dropped onto a stair pyramid edge comes to rest without NaN", "[sim]") {
  const auto model = test::AnymalModel();
  terrain::TileRaster tile(80, 80, 0.1, 0.005);
  terrain::PyramidStairs(tile, 0.31, 0.05 + 0.18 * 0.7, 1.0);  // 0.176 m steps
  // The 8 m tile in the middle of a 14 m field: a robot that tumbles down stays on the mesh.
  const auto field = test::MakeField(140, 140, 0.1, [&](double x, double y) {
    const int ix = static_cast<int>(std::lround(x / 0.1 + 39.5)),
              iy = static_cast<int>(std::lround(y / 0.1 + 39.5));
    return ix >= 0 && ix < 80 && iy >= 0 && iy < 80 ? tile.at(ix, iy) * 0.005 : 0.0;
  });
  RobotBatch batch(model, &field, 3, 1);
  // Straddling the riser of ring 3 (tile x = 0.9 m: left feet on ring 2, right feet on ring 3),
  // along it and at 17 degrees to it, and across its corner.
  const double edge = -3.95 + 0.9;
  const std::vector<std::pair<Vec3, double>> drops = {{Vec3(edge, 0.0, 1.15), M_PI / 2},
                                                      {Vec3(edge, 1.0, 1.15), M_PI / 2 + 0.3},
                                                      {Vec3(edge, edge, 1.3), 0.78}};
  for (int i = 0; i < 3; ++i) {
    InitialState s;
    s.p_GB_G = drops[i].first;
    s.q_GB = Eigen::AngleAxisd(drops[i].second, Vec3::UnitZ());
    batch.SetInitialState(i, s);
  }
  // Two of them roll down the stairs (a robot holding its default pose is not stable across a
  // 0.18 m riser, on either surface); all must stop, and no foot may end up inside a step.
  double deepest_m = 0.0;
  for (int k = 0; k < 300; ++k) {  // 6 s
    batch.Step();
    for (int i = 0; i < 3; ++i)
      for (const Vec3& p : batch.data(i).p_GF_G) {
        SphereContacts touch;
        const int n = batch.surface().Touch(p, 0.03, touch);
        for (int c = 0; c < n; ++c) deepest_m = std::max(deepest_m, touch[c].penetration_m);
      }
  }
  CHECK(deepest_m < 0.03);  // never past the centre
  for (int i = 0; i < 3; ++i) {
    const RobotData& d = batch.data(i);
    for (double v : d.q) REQUIRE(std::isfinite(v));
    CHECK(v_GB_G(d).norm() < 0.05);
    CHECK(w_GB_G(d).norm() < 0.1);
  }
}

}  // namespace
}  // namespace mtac::sim
