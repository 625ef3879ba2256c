#pragma once
// The terrain artifact (schema "mtac.terrain", see docs/artifacts.md): a heightfield, the table of
// tiles it was built from, and, for evaluation rows and test maps, the courses to run on it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/provenance.h"
#include "terrain/heightfield.h"
#include "terrain/terrain_config.h"

namespace mtac::terrain {

inline constexpr const char* kTerrainSchema = "mtac.terrain";
inline constexpr int kTerrainSchemaVersion = 1;
inline constexpr int kTerrainStageVersion = 1;

// One tile of the grid: a terrain family at a difficulty.
struct Tile {
  int row = 0;         // index along world x: difficulty level (curricula) or section (courses)
  int col = 0;         // index along world y: terrain column (curricula) or course
  std::string family;  // e.g. "stairs_pyramid"
  double difficulty = 0.0;           // in [0, 1]
  std::string parameters;            // effective generator parameters, "key=value ..." (SI)
  std::array<double, 4> bounds_m{};  // x_min, x_max, y_min, y_max in G
  std::array<double, 3>
      origin_m{};  // spawn origin in G: tile centre, z = max height of centre 2 m x 2 m
};

// A straight course along +x (evaluation row or test map): start before the first section,
// success when the base crosses the finish line x = finish_x_m.
struct Course {
  std::string name;                 // e.g. "stairs_s0.5_r0"
  std::string terrain_type;         // evaluation type or "test_map"
  double difficulty_scale = 1.0;    // s; section k of 5 has difficulty s * k / 5
  int realization = 0;              // index among courses with the same type and scale
  std::array<double, 3> start_m{};  // robot start position in G (z = ground height)
  double start_x_m = 0.0;           // start line
  double finish_x_m = 0.0;          // finish line
  double y_min_m = 0.0;             // lateral extent of the course
  double y_max_m = 0.0;
};

struct TerrainMap {
  std::string layout;  // "curriculum", "eval_rows" or "test_map"
  int num_rows =
      0;  // tiles along world x; tile (row, col) spans x in [row, row + 1) * tile_length_m
  int num_cols = 0;            // tiles along world y; and y in [col, col + 1) * tile_width_m
  double tile_length_m = 8.0;  // along x
  double tile_width_m = 8.0;   // along y
  Heightfield heightfield;
  std::vector<Tile> tiles;      // row-major: tiles[row * num_cols + col]
  std::vector<Course> courses;  // empty for curricula
};

// The index into map.tiles of the tile under (x_m, y_m) in G, or -1 outside every tile.
int TileAt(const TerrainMap& map, double x_m, double y_m);

// The provenance header of a terrain artifact made from this config (for stage skipping).
// `generator_version` (TerrainGeneratorVersion) enters the identity when above 1, so a generator
// change for one kind of terrain makes only those files stale.
ArtifactHeader TerrainHeader(const std::string& config_yaml, uint64_t seed,
                             int generator_version = 1);

// The version of the code that generates this config's terrain beyond kTerrainStageVersion:
// 2 for a test map with difficulty bands (their courses were re-keyed on 2026-12-17); else 1.
int TerrainGeneratorVersion(const TerrainConfig& config);

// Writes a terrain artifact atomically (PATH.tmp, then rename), with provenance.
void WriteTerrainFile(const std::filesystem::path& path, const TerrainMap& map,
                      const std::string& config_yaml, uint64_t seed, int generator_version = 1);

// Reads a terrain artifact, checking schema and version; errors name the file and dataset.
TerrainMap ReadTerrainFile(const std::filesystem::path& path);

}  // namespace mtac::terrain
