// Tile generators against values worked out by hand from the previous work's formulas
// (docs/previous_work.md, sections 1.3-1.4), 80 x 80 px tiles of 0.1 m, height unit 0.005 m.

#include "terrain/generators.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "terrain/families.h"

using namespace mtac::terrain;

namespace {

TileRaster NewTile() { return TileRaster(80, 80, 0.1, 0.005); }

TileRaster Family(const std::string& family, double d, uint64_t seed = 1) {
  TileRaster tile = NewTile();
  mtac::Rng rng = mtac::MakeRng(seed, "terrain", 0);
  GenerateTile(family, d, FamilyParams{}, rng, tile);
  return tile;
}

}  // namespace

TEST_CASE("Stair pyramid at d = 0.5: 9 steps of 0.14 m on 0.30 m treads", "[terrain][stairs]") {
  // step = 0.05 + 0.18 * 0.5 = 0.14 m = 28 units; tread int(0.31 / 0.1) = 3 px = 0.30 m;
  // rings shrink 80 -> 74 -> ... -> 26 px while the side exceeds the 30 px platform: 9 steps.
  const TileRaster t = Family("stairs_pyramid", 0.5);
  for (int x = 0; x < 3; ++x) CHECK(t.at(x, 40) == 0);  // outer 3 px ring stays at 0
  for (int ring = 1; ring <= 9; ++ring) {
    const int x = 3 * ring;
    INFO("ring " << ring);
    CHECK(t.at(x, 40) == 28 * ring);
    CHECK(t.at(x + 2, 40) == 28 * ring);  // the tread is 3 px wide
  }
  CHECK(t.at(40, 40) == 252);  // 9 * 0.14 = 1.26 m centre
  std::set<int> levels(t.units.begin(), t.units.end());
  CHECK(levels.size() == 10);  // 0 and 9 steps
  // The central flat square is 26 px: x in [27, 53).
  CHECK(t.at(27, 27) == 252);
  CHECK(t.at(26, 40) == 224);
  CHECK(t.at(52, 52) == 252);
  CHECK(t.at(53, 40) == 224);
}

TEST_CASE("Stair pit is the stair pyramid mirrored below zero", "[terrain][stairs]") {
  const TileRaster up = Family("stairs_pyramid", 0.7);
  const TileRaster pit = Family("stairs_pit", 0.7);
  for (size_t i = 0; i < up.units.size(); ++i) REQUIRE(pit.units[i] == -up.units[i]);
  CHECK(up.at(40, 40) == 9 * 35);  // 0.05 + 0.18 * 0.7 = 0.176 m -> 35 units (0.175 m)
}

TEST_CASE("Pyramid slope at d = 0.5: 160-unit tent clipped to a 62-unit plateau",
          "[terrain][slope]") {
  // H = int(0.2 * 20 * 40) = 160 units; plateau = h(25, 25) = int(160 * 25/40 * 25/40) = 62.
  const TileRaster t = Family("slope_pyramid", 0.5);
  CHECK(*std::max_element(t.units.begin(), t.units.end()) == 62);
  CHECK(t.at(40, 40) == 62);
  CHECK(t.at(0, 40) == 0);
  CHECK(t.at(10, 40) == static_cast<int>(160 * (10 / 40.0) * 1.0) - 0);  // 40 < 62, unclipped
  const TileRaster pit = Family("slope_pit", 0.5);
  CHECK(*std::min_element(pit.units.begin(), pit.units.end()) == -62);
  // d = 0.1 row of the table in docs/previous_work.md, section 1.3: H = 32, plateau 12 units.
  CHECK(Family("slope_pyramid", 0.1).at(40, 40) == 12);
}

TEST_CASE("Discrete obstacles at d = 0.5 use heights {-30, -15, 15, 30} units and a flat centre",
          "[terrain][steps]") {
  // h = 0.05 + 0.2 * 0.5 = 0.15 m = 30 units; levels {-h, -h//2, h//2, h} = {-30, -15, 15, 30}.
  const TileRaster t = Family("discrete_obstacles", 0.5);
  const std::set<int> allowed = {0, -30, -15, 15, 30};
  int blocks = 0;
  for (int v : t.units) {
    REQUIRE(allowed.count(v) == 1);
    blocks += v != 0;
  }
  CHECK(blocks > 0);
  for (int x = 25; x < 55; ++x)
    for (int y = 25; y < 55; ++y) REQUIRE(t.at(x, y) == 0);
  // Odd heights use floor division: d = 0.6 gives h = 33 units and levels -17 / +16.
  const TileRaster odd = Family("discrete_obstacles", 0.6);
  const std::set<int> odd_allowed = {0, -33, -17, 16, 33};
  for (int v : odd.units) REQUIRE(odd_allowed.count(v) == 1);
}

TEST_CASE("Stepping stones at d = 0.5 are 8 px with 1 px holes", "[terrain][stones]") {
  // size = 1.5 * (1.05 - 0.5) = 0.825 m -> 8 px; distance 0.1 m -> 1 px; stones at -1 unit.
  const TileRaster t = Family("stepping_stones", 0.5);
  for (int v : t.units) REQUIRE((v == -2000 || v == -1 || v == 0));
  // Rows of stones run along x; the band y = 8 (between the first two rows) is all hole outside
  // the central 4 m platform [20, 60).
  for (int x = 0; x < 20; ++x) CHECK(t.at(x, 8) == -2000);
  int stone_pixels = 0;
  for (int x = 0; x < 20; ++x) stone_pixels += t.at(x, 3) == -1;
  CHECK(stone_pixels >= 16);  // 8-px stones with 1-px holes cover about 8/9 of a row
  CHECK(t.at(40, 40) == 0);
}

TEST_CASE("Gap and pit follow legged_gym's own geometry", "[terrain][gap]") {
  // Gap d = 0.5: 5 px; ring [40 - 30, 40 + 30) at -1000 minus the kept square [15, 65).
  const TileRaster gap = Family("gap", 0.5);
  CHECK(gap.at(9, 40) == 0);
  CHECK(gap.at(10, 40) == -1000);
  CHECK(gap.at(14, 40) == -1000);
  CHECK(gap.at(15, 40) == 0);
  CHECK(gap.at(40, 40) == 0);
  // Pit d = 0.5: 0.5 m = 100 units down over [20, 60).
  const TileRaster pit = Family("pit", 0.5);
  CHECK(pit.at(19, 40) == 0);
  CHECK(pit.at(20, 40) == -100);
  CHECK(pit.at(59, 59) == -100);
  CHECK(pit.at(60, 40) == 0);
}

TEST_CASE("Bumps grow with difficulty; rough slope noise is fixed at +-10 units",
          "[terrain][bumps]") {
  // bumps: max = 0.02 + 0.08 d -> d = 0 : 4 units, d = 1 : 20 units.
  for (double d : {0.0, 0.5, 1.0}) {
    const TileRaster t = Family("bumps", d);
    const int limit = static_cast<int>((0.02 + 0.08 * d) / 0.005);
    const auto [lo, hi] = std::minmax_element(t.units.begin(), t.units.end());
    INFO("d = " << d);
    CHECK(*lo >= -limit);
    CHECK(*hi <= limit);
    CHECK(*hi - *lo >= limit);  // the range is actually used
  }
  const TileRaster flat = NewTile();
  TileRaster rough = Family("rough_slope", 0.0);  // slope 0: noise only
  const auto [lo, hi] = std::minmax_element(rough.units.begin(), rough.units.end());
  CHECK(*lo >= -10);
  CHECK(*hi <= 10);
  CHECK(*hi - *lo >= 10);
  (void)flat;
}
