#include "env/terrain_curriculum.h"

#include <catch2/catch.hpp>

using mtac::env::UpdateTerrainLevel;

TEST_CASE("The terrain curriculum promotes, demotes and re-samples as legged_gym",
          "[env][curriculum]") {
  mtac::Rng rng(1);
  // Past half a tile (4 m of 8 m): promoted.
  auto up = UpdateTerrainLevel(3, 4.5, 1.0, 20.0, 8.0, 10, rng);
  CHECK(up.promoted);
  CHECK(up.level == 4);
  // Exactly half a tile is not past it; 1 m/s for 20 s commands 20 m, half of it is 10 m: demoted.
  auto down = UpdateTerrainLevel(3, 4.0, 1.0, 20.0, 8.0, 10, rng);
  CHECK(down.demoted);
  CHECK(down.level == 2);
  // A slow command asks for less: 0.3 m/s -> 3 m, walking 3.5 m keeps the level.
  auto stay = UpdateTerrainLevel(3, 3.5, 0.3, 20.0, 8.0, 10, rng);
  CHECK_FALSE(stay.promoted);
  CHECK_FALSE(stay.demoted);
  CHECK(stay.level == 3);
  // Zero commands are never demoted; level 0 stays at 0.
  CHECK(UpdateTerrainLevel(0, 0.0, 0.0, 20.0, 8.0, 10, rng).level == 0);
  CHECK(UpdateTerrainLevel(0, 1.0, 1.0, 20.0, 8.0, 10, rng).level == 0);
  // Promoted past the top level: re-sampled uniformly over all levels.
  int seen_low = 0;
  for (int i = 0; i < 200; ++i) {
    const int level = UpdateTerrainLevel(9, 5.0, 1.0, 20.0, 8.0, 10, rng).level;
    REQUIRE(level >= 0);
    REQUIRE(level <= 9);
    seen_low += level < 5;
  }
  CHECK(seen_low > 50);
}
