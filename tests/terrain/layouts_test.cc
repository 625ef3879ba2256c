#include "terrain/layouts.h"

#include <catch2/catch.hpp>

#include <cstring>

#include "core/config.h"

using namespace mtac::terrain;

namespace {

TerrainConfig Config(const std::string& yaml) {
  return mtac::config::LoadFromText<TerrainConfig>(yaml, "test.yaml");
}

const char* kGeneralist = R"(
curriculum:
  num_rows: 10
  num_cols: 20
  families:
    - {family: slope_pit, proportion: 0.05}
    - {family: slope_pyramid, proportion: 0.05}
    - {family: rough_slope, proportion: 0.1}
    - {family: stairs_pit, proportion: 0.35}
    - {family: stairs_pyramid, proportion: 0.25}
    - {family: discrete_obstacles, proportion: 0.2}
)";

}  // namespace

TEST_CASE("The generalist columns follow legged_gym's proportions", "[terrain][layout]") {
  const auto columns = CurriculumColumnFamilies(Config(kGeneralist).curriculum);
  REQUIRE(columns.size() == 20);
  CHECK(columns[0] == "slope_pit");
  CHECK(columns[1] == "slope_pyramid");
  CHECK(columns[2] == "rough_slope");
  CHECK(columns[3] == "rough_slope");
  for (int j = 4; j <= 10; ++j) CHECK(columns[j] == "stairs_pit");
  for (int j = 11; j <= 15; ++j) CHECK(columns[j] == "stairs_pyramid");
  for (int j = 16; j <= 19; ++j) CHECK(columns[j] == "discrete_obstacles");
}

TEST_CASE("A curriculum has 1300 x 1300 cells, difficulty row / 10 and spawn origins",
          "[terrain][layout]") {
  const TerrainMap map =
      BuildTerrain(Config("curriculum: {families: [{family: stairs_pyramid, proportion: 1}]}"));
  CHECK(map.heightfield.nx == 1300);
  CHECK(map.heightfield.ny == 1300);
  CHECK(map.heightfield.origin_x_m == Approx(-25.0));
  REQUIRE(map.tiles.size() == 100);
  const Tile& t = map.tiles[5 * 10 + 3];
  CHECK(t.row == 5);
  CHECK(t.col == 3);
  CHECK(t.difficulty == 0.5);
  CHECK(t.bounds_m == std::array<double, 4>{40.0, 48.0, 24.0, 32.0});
  // Spawn origin: tile centre, z = highest point of the central 2 m x 2 m = the 1.26 m platform.
  CHECK(t.origin_m[0] == 44.0);
  CHECK(t.origin_m[1] == 28.0);
  CHECK(t.origin_m[2] == Approx(1.26));
  CHECK(HeightAt(map.heightfield, 44.0, 28.0) == Approx(1.26));
  CHECK(t.parameters == "step_height_m=0.14 step_width_m=0.3 platform_size_m=3");
  CHECK(map.tiles[0].difficulty == 0.0);
  CHECK(map.tiles[99].difficulty == 0.9);  // never reaches 1 (docs/previous_work.md, section 1.2)
}

TEST_CASE("Same seed gives identical heights; another seed changes bumps but not stairs",
          "[terrain][determinism]") {
  const char* mixed =
      "curriculum: {num_rows: 3, num_cols: 2, families: [{family: bumps, proportion: 0.5}, "
      "{family: stairs_pit, proportion: 0.5}]}\nseed: ";
  const TerrainMap a = BuildTerrain(Config(std::string(mixed) + "1"));
  const TerrainMap b = BuildTerrain(Config(std::string(mixed) + "1"));
  const TerrainMap c = BuildTerrain(Config(std::string(mixed) + "2"));
  REQUIRE(a.heightfield.height_m.size() == b.heightfield.height_m.size());
  CHECK(std::memcmp(a.heightfield.height_m.data(), b.heightfield.height_m.data(),
                    a.heightfield.height_m.size() * sizeof(float)) == 0);
  const auto& f = a.heightfield;
  bool bumps_differ = false;
  bool stairs_differ = false;
  for (int ix = 0; ix < f.nx; ++ix)
    for (int iy = 0; iy < f.ny; ++iy) {
      const double y = f.origin_y_m + iy * f.cell_size_m;
      const bool differs = a.heightfield.at(ix, iy) != c.heightfield.at(ix, iy);
      if (y >= 0.0 && y < 8.0) bumps_differ |= differs;
      if (y >= 8.0 && y < 16.0) stairs_differ |= differs;
    }
  CHECK(bumps_differ);
  CHECK_FALSE(stairs_differ);
}

TEST_CASE("Evaluation rows: 1 x 5 rows with section difficulty s * k / 5 and finish lines",
          "[terrain][eval]") {
  const TerrainMap map = BuildTerrain(Config(R"(
layout: eval_rows
raster: {border_size_m: 5}
eval_rows:
  types: [{name: stairs, family: stairs_pyramid}, {name: steps, family: discrete_obstacles}]
  difficulty_scales: [0.5, 1.0]
  num_realizations: 2
)"));
  REQUIRE(map.courses.size() == 8);  // 2 types x 2 scales x 2 realizations
  CHECK(map.num_rows == 5);
  CHECK(map.num_cols == 8);
  const Course& c = map.courses[2];  // stairs, s = 1.0, realization 0
  CHECK(c.terrain_type == "stairs");
  CHECK(c.difficulty_scale == 1.0);
  CHECK(c.name == "stairs_s1_r0");
  CHECK(c.start_m[0] == -2.0);
  CHECK(c.finish_x_m == 40.0);
  CHECK(c.y_min_m == 16.0);
  CHECK(c.y_max_m == 24.0);
  for (int k = 0; k < 5; ++k) {
    CHECK(map.tiles[k * 8 + 2].difficulty == Approx(1.0 * (k + 1) / 5));
    CHECK(map.tiles[k * 8 + 0].difficulty == Approx(0.5 * (k + 1) / 5));
  }
  // Realizations of a random type differ; scales of one realization share the block layout.
  const auto& f = map.heightfield;
  const auto tile_sum = [&](int course, int section) {
    double s = 0;
    for (double x = section * 8 + 0.05; x < section * 8 + 8; x += 0.1)
      for (double y = course * 8 + 0.05; y < course * 8 + 8; y += 0.1)
        s += std::abs(HeightAt(f, x, y));
    return s;
  };
  CHECK(tile_sum(4, 2) != tile_sum(5, 2));  // steps s0.5 r0 vs r1
}

TEST_CASE("Evaluation rows of the release's protocol: d = s (k - 1) / 5, stairs halved",
          "[terrain][eval]") {
  const std::string text = R"(
layout: eval_rows
raster: {border_size_m: 5}
eval_rows:
  types: [{name: stairs, family: stairs_pyramid}, {name: steps, family: discrete_obstacles}]
  difficulty_scales: [1.0]
  section_difficulty: {rule: release, factors: [{type: stairs, factor: 0.5}]}
)";
  const TerrainMap map = BuildTerrain(Config(text));
  REQUIRE(map.num_cols == 2);
  for (int k = 0; k < 5; ++k) {
    CHECK(map.tiles[k * 2 + 0].difficulty == Approx(0.5 * k / 5));  // stairs: 0, 0.1, ..., 0.4
    CHECK(map.tiles[k * 2 + 1].difficulty == Approx(1.0 * k / 5));  // steps: 0, 0.2, ..., 0.8
  }
  // The section is written back (a stored config keeps it); the mtac rule without factors is not.
  CHECK(mtac::config::ToYaml(Config(text)).find("section_difficulty") != std::string::npos);
  CHECK(mtac::config::ToYaml(Config("layout: eval_rows\nraster: {border_size_m: 5}\n"))
            .find("section_difficulty") == std::string::npos);
  // A factor for a type the rows do not have is an error naming the key.
  CHECK_THROWS_WITH(
      Config("layout: eval_rows\nraster: {border_size_m: 5}\neval_rows: {section_difficulty: "
             "{factors: [{type: stair, factor: 0.5}]}}\n"),
      Catch::Contains("eval_rows.section_difficulty.factors: type 'stair' is not one of "
                      "eval_rows.types"));
}

TEST_CASE("Test maps draw families and difficulties within range, reproducibly",
          "[terrain][test_map]") {
  const auto config = Config(
      "layout: test_map\nraster: {border_size_m: 5}\ntest_map: {num_maps: 3, num_sections: 4, "
      "difficulty_range: [0.3, 0.6]}\n");
  const TerrainMap a = BuildTerrain(config);
  const TerrainMap b = BuildTerrain(config);
  REQUIRE(a.courses.size() == 3);
  REQUIRE(a.tiles.size() == 12);
  for (size_t i = 0; i < a.tiles.size(); ++i) {
    CHECK(a.tiles[i].difficulty >= 0.3);
    CHECK(a.tiles[i].difficulty <= 0.6);
    CHECK(a.tiles[i].family == b.tiles[i].family);
  }
  CHECK(a.courses[1].finish_x_m == 32.0);
}

TEST_CASE(
    "Test-map bands add courses of one difficulty and leave the held-out courses as they were",
    "[terrain][test_map]") {
  const std::string base =
      "layout: test_map\nraster: {border_size_m: 5}\ntest_map: {num_maps: 2, num_sections: 3, "
      "difficulty_range: [0.3, 0.6]";
  const TerrainMap plain = BuildTerrain(Config(base + "}\n"));
  const TerrainMap banded = BuildTerrain(
      Config(base + ", bands: {difficulty_scales: [0.25, 0.75], num_maps: 3, families: [{family: "
                    "rough_slope, proportion: 1}]}}\n"));
  REQUIRE(banded.courses.size() == 2 + 2 * 3);
  REQUIRE(banded.num_cols == 8);
  for (int j = 0; j < 8; ++j) {
    const Course& c = banded.courses[j];
    const bool band = j >= 2;
    CHECK(c.terrain_type == (band ? "test_map_band" : "test_map"));
    if (band) CHECK(c.difficulty_scale == (j < 5 ? 0.25 : 0.75));
    CHECK(c.realization == (band ? (j - 2) % 3 : j));
    for (int k = 0; k < 3; ++k) {
      const Tile& t = banded.tiles[k * 8 + j];
      if (band) {
        CHECK(t.difficulty == c.difficulty_scale);
        CHECK(t.family == "rough_slope");
      } else {
        CHECK(t.difficulty == plain.tiles[k * 2 + j].difficulty);
        CHECK(t.family == plain.tiles[k * 2 + j].family);
      }
    }
  }
  CHECK(banded.courses[3].name == "test_map_band_s0.25_r1");
  // A band course does not depend on the held-out courses or on the other bands: with 3 held-out
  // courses and the 0.75 band alone, its course r1 has the same ground, height by height.
  const TerrainMap other = BuildTerrain(Config(
      "layout: test_map\nraster: {border_size_m: 5}\ntest_map: {num_maps: 3, num_sections: 3, "
      "difficulty_range: [0.3, 0.6], bands: {difficulty_scales: [0.75], num_maps: 3, families: "
      "[{family: rough_slope, proportion: 1}]}}\n"));
  REQUIRE(other.courses[4].name == "test_map_band_s0.75_r1");
  REQUIRE(banded.courses[6].name == "test_map_band_s0.75_r1");
  const auto cells_of = [](const TerrainMap& m, int column) {
    std::vector<float> h;
    const int cells = static_cast<int>(m.tile_width_m / m.heightfield.cell_size_m);
    const int y0 = static_cast<int>(
        (m.tiles[column].bounds_m[2] - m.heightfield.origin_y_m) / m.heightfield.cell_size_m + 0.5);
    for (int ix = 0; ix < m.heightfield.nx; ++ix)
      for (int iy = y0; iy < y0 + cells; ++iy) h.push_back(m.heightfield.at(ix, iy));
    return h;
  };
  CHECK(cells_of(other, 4) == cells_of(banded, 6));
  // The held-out courses' ground is the same height by height (the first 2 tiles across, and the
  // border before them).
  const Heightfield& a = plain.heightfield;
  const Heightfield& b = banded.heightfield;
  REQUIRE(a.nx == b.nx);
  const int held_out_cells = static_cast<int>((5.0 + 2 * 8.0) / a.cell_size_m);
  for (int ix = 0; ix < a.nx; ++ix)
    for (int iy = 0; iy < held_out_cells; ++iy) REQUIRE(a.at(ix, iy) == b.at(ix, iy));
}

TEST_CASE("Cross-field config errors are reported", "[terrain][config]") {
  CHECK_THROWS_WITH(Config("curriculum: {families: [{family: bumps, proportion: 0.5}]}"),
                    "test.yaml: curriculum.families: expected proportions summing to 1, got 0.5");
  CHECK_THROWS_WITH(
      Config("curriculum: {families: [{family: lava, proportion: 1}]}"),
      Catch::StartsWith("test.yaml: curriculum.families[0].family: expected one of {flat,"));
  CHECK_THROWS_WITH(
      Config(
          "layout: test_map\nraster: {border_size_m: 5}\ntest_map: {difficulty_range: [0.8, 0.2]}"),
      "test.yaml: test_map.difficulty_range: expected a [min, max] pair with min <= max, got [0.8, "
      "0.2]");
  CHECK_THROWS_WITH(Config("layout: eval_rows\nraster: {border_size_m: 1}"),
                    Catch::StartsWith("test.yaml: raster.border_size_m: expected at least"));
}
