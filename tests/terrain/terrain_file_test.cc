#include "terrain/terrain_file.h"

#include <catch2/catch.hpp>

#include "core/config.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "terrain/layouts.h"
#include "terrain/picture.h"
#include "test_util.h"

using namespace mtac::terrain;

TEST_CASE("A terrain artifact round-trips every dataset and records provenance",
          "[terrain][hdf5]") {
  mtac::testing::TempDir dir("terrain_file");
  const auto config = mtac::config::LoadFromText<TerrainConfig>(
      "layout: eval_rows\nseed: 3\nraster: {border_size_m: 4}\neval_rows: {num_sections: 2}\n",
      "t.yaml");
  const TerrainMap map = BuildTerrain(config);
  const auto path = dir / "t.h5";
  WriteTerrainFile(path, map, mtac::config::ToYaml(config), config.seed);
  const TerrainMap back = ReadTerrainFile(path);
  CHECK(back.layout == "eval_rows");
  CHECK(back.num_rows == map.num_rows);
  CHECK(back.num_cols == map.num_cols);
  CHECK(back.heightfield.nx == map.heightfield.nx);
  CHECK(back.heightfield.ny == map.heightfield.ny);
  CHECK(back.heightfield.height_m == map.heightfield.height_m);
  CHECK(back.heightfield.origin_x_m == map.heightfield.origin_x_m);
  CHECK(back.heightfield.cell_size_m == map.heightfield.cell_size_m);
  REQUIRE(back.tiles.size() == map.tiles.size());
  for (size_t i = 0; i < map.tiles.size(); ++i) {
    CHECK(back.tiles[i].family == map.tiles[i].family);
    CHECK(back.tiles[i].difficulty == map.tiles[i].difficulty);
    CHECK(back.tiles[i].parameters == map.tiles[i].parameters);
    CHECK(back.tiles[i].origin_m == map.tiles[i].origin_m);
    CHECK(back.tiles[i].bounds_m == map.tiles[i].bounds_m);
  }
  REQUIRE(back.courses.size() == map.courses.size());
  for (size_t i = 0; i < map.courses.size(); ++i) {
    CHECK(back.courses[i].name == map.courses[i].name);
    CHECK(back.courses[i].start_m == map.courses[i].start_m);
    CHECK(back.courses[i].finish_x_m == map.courses[i].finish_x_m);
    CHECK(back.courses[i].y_max_m == map.courses[i].y_max_m);
  }
  const mtac::h5::Reader r(path);
  const mtac::Provenance p = mtac::ReadProvenance(r);
  CHECK(p.schema == "mtac.terrain");
  CHECK(p.seed == 3);
  CHECK(mtac::config::LoadFromText<TerrainConfig>(p.config_yaml, "stored").eval_rows.num_sections ==
        2);
}

TEST_CASE("Reading a wrong-schema, truncated or incomplete terrain file fails clearly",
          "[terrain][hdf5]") {
  mtac::testing::TempDir dir("terrain_bad");
  const auto other = dir / "other.h5";
  {
    mtac::h5::Writer w(other);
    mtac::WriteProvenance(w, {"mtac.policy", 1, "train-expert", 1, "", 0, {}});
    w.Commit();
  }
  CHECK_THROWS_WITH(ReadTerrainFile(other),
                    other.string() + ": schema is 'mtac.policy', expected 'mtac.terrain'");
  const auto incomplete = dir / "incomplete.h5";
  {
    mtac::h5::Writer w(incomplete);
    mtac::WriteProvenance(w, {"mtac.terrain", 1, "terrain", 1, "", 0, {}});
    w.SetAttribute("/", "layout", "curriculum");
    w.SetAttribute("/", "num_rows", int64_t{1});
    w.SetAttribute("/", "num_cols", int64_t{1});
    w.Commit();
  }
  CHECK_THROWS_WITH(ReadTerrainFile(incomplete),
                    incomplete.string() + ": missing dataset /height_m");
  const auto config =
      mtac::config::LoadFromText<TerrainConfig>("curriculum: {num_rows: 2, num_cols: 2}", "t");
  const auto good = dir / "good.h5";
  WriteTerrainFile(good, BuildTerrain(config), "", 1);
  const auto truncated = dir / "truncated.h5";
  std::filesystem::copy_file(good, truncated);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(good) / 3);
  CHECK_THROWS_WITH(ReadTerrainFile(truncated), Catch::StartsWith(truncated.string() + ": "));
}

TEST_CASE("The picture is a PNG with one pixel per cell", "[terrain][picture]") {
  mtac::testing::TempDir dir("terrain_picture");
  const auto config = mtac::config::LoadFromText<TerrainConfig>(
      "curriculum: {num_rows: 2, num_cols: 3, families: [{family: stairs_pyramid, proportion: "
      "1}]}\n"
      "raster: {border_size_m: 1}",
      "t");
  const TerrainMap map = BuildTerrain(config);
  WriteTerrainPicture(map, dir / "p.png");
  const std::string bytes = mtac::testing::ReadText(dir / "p.png");
  REQUIRE(bytes.size() > 24);
  CHECK(bytes.substr(1, 3) == "PNG");
  // IHDR width and height (big-endian) at bytes 16-23: width = ny, height = nx.
  const auto be32 = [&](size_t at) {
    return (uint32_t(uint8_t(bytes[at])) << 24) | (uint32_t(uint8_t(bytes[at + 1])) << 16) |
           (uint32_t(uint8_t(bytes[at + 2])) << 8) | uint32_t(uint8_t(bytes[at + 3]));
  };
  CHECK(be32(16) == static_cast<uint32_t>(map.heightfield.ny));
  CHECK(be32(20) == static_cast<uint32_t>(map.heightfield.nx));
}
