// The bilinear surface (contact.terrain_surface: bilinear, the ablation) reproduces mtac's contact
// before the trimesh bit for bit: the hash of 4 robots' states after 1 s of random actions on
// stairs over bumps, recorded with the code of commit fa795ab (before the terrain surfaces) and the
// reference BLAS / LAPACK. With OpenBLAS's LAPACK the same code gave 13656251338442800990 (the
// math-libraries test runs this case with OpenBLAS first on LD_LIBRARY_PATH: the pinned libraries
// must still give the reference hash).
#include <catch2/catch.hpp>

#include "bilinear_golden.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

TEST_CASE("the bilinear surface reproduces the previous contact bit for bit", "[sim][golden]") {
  SimConfig config;
  config.contact.terrain_surface = "bilinear";
  config.contact.method = ContactMethodConfig::Legacy();  // the previous contact: spheres, LU
  CHECK(golden::TrajectoryHash(test::AnymalModel(config)) == 18289292227961923910ull);
}

TEST_CASE("the trimesh surface gives other trajectories on stairs", "[sim]") {
  CHECK(golden::TrajectoryHash(test::AnymalModel()) != 18289292227961923910ull);
}

}  // namespace
}  // namespace mtac::sim
