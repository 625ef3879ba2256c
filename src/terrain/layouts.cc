#include "terrain/layouts.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "terrain/families.h"

namespace mtac::terrain {
namespace {

struct TileSpec {
  std::string family;
  double difficulty = 0.0;
  uint64_t stream_index = 0;
};

// Places tiles (row-major specs over num_rows x num_cols) into one heightfield with a border.
TerrainMap Compose(const TerrainConfig& config, int num_rows, int num_cols,
                   const std::vector<TileSpec>& specs) {
  const RasterConfig& r = config.raster;
  // The size is checked in floating point before anything is allocated or converted to int.
  const double cells_x = num_rows * std::floor(r.tile_length_m / r.horizontal_scale_m) +
                         2 * std::floor(r.border_size_m / r.horizontal_scale_m);
  const double cells_y = num_cols * std::floor(r.tile_width_m / r.horizontal_scale_m) +
                         2 * std::floor(r.border_size_m / r.horizontal_scale_m);
  if (cells_x * cells_y > kMaxHeightfieldCells) {
    std::ostringstream m;
    m << std::fixed << std::setprecision(0) << "terrain: the heightfield would have " << cells_x
      << " x " << cells_y << " cells, more than the " << kMaxHeightfieldCells
      << " accepted (raster.horizontal_scale_m, raster.tile_length_m, raster.tile_width_m, "
         "raster.border_size_m and the numbers of rows and columns set it)";
    throw Error(m.str());
  }
  const int tile_px = static_cast<int>(r.tile_length_m / r.horizontal_scale_m);
  const int tile_py = static_cast<int>(r.tile_width_m / r.horizontal_scale_m);
  const int border = static_cast<int>(r.border_size_m / r.horizontal_scale_m);
  TerrainMap map;
  map.num_rows = num_rows;
  map.num_cols = num_cols;
  map.tile_length_m = r.tile_length_m;
  map.tile_width_m = r.tile_width_m;
  Heightfield& f = map.heightfield;
  f.nx = num_rows * tile_px + 2 * border;
  f.ny = num_cols * tile_py + 2 * border;
  f.cell_size_m = r.horizontal_scale_m;
  f.origin_x_m = -border * r.horizontal_scale_m;
  f.origin_y_m = -border * r.horizontal_scale_m;
  f.height_m.assign(static_cast<size_t>(f.nx) * f.ny, 0.0f);

  // The central 2 m x 2 m of a tile, in tile pixels, for the spawn height
  // (docs/previous_work.md, section 1.6).
  const int sx0 = static_cast<int>((r.tile_length_m / 2.0 - 1) / r.horizontal_scale_m);
  const int sx1 = static_cast<int>((r.tile_length_m / 2.0 + 1) / r.horizontal_scale_m);
  const int sy0 = static_cast<int>((r.tile_width_m / 2.0 - 1) / r.horizontal_scale_m);
  const int sy1 = static_cast<int>((r.tile_width_m / 2.0 + 1) / r.horizontal_scale_m);

  for (int i = 0; i < num_rows; ++i) {
    for (int j = 0; j < num_cols; ++j) {
      const TileSpec& spec = specs[static_cast<size_t>(i) * num_cols + j];
      TileRaster raster(tile_px, tile_py, r.horizontal_scale_m, r.vertical_scale_m);
      Rng rng = MakeRng(config.seed, "terrain", spec.stream_index);
      Tile tile;
      tile.row = i;
      tile.col = j;
      tile.family = spec.family;
      tile.difficulty = spec.difficulty;
      tile.parameters =
          GenerateTile(spec.family, spec.difficulty, config.family_params, rng, raster);
      int32_t spawn_units = raster.at(std::min(sx0, tile_px - 1), std::min(sy0, tile_py - 1));
      for (int x = sx0; x < std::min(sx1, tile_px); ++x)
        for (int y = sy0; y < std::min(sy1, tile_py); ++y)
          spawn_units = std::max(spawn_units, raster.at(x, y));
      for (int x = 0; x < tile_px; ++x)
        for (int y = 0; y < tile_py; ++y)
          f.at(border + i * tile_px + x, border + j * tile_py + y) =
              static_cast<float>(raster.at(x, y) * r.vertical_scale_m);
      tile.bounds_m = {i * r.tile_length_m, (i + 1) * r.tile_length_m, j * r.tile_width_m,
                       (j + 1) * r.tile_width_m};
      tile.origin_m = {(i + 0.5) * r.tile_length_m, (j + 0.5) * r.tile_width_m,
                       spawn_units * r.vertical_scale_m};
      map.tiles.push_back(tile);
    }
  }
  return map;
}

// A course along +x through the tiles of column `col`.
Course MakeCourse(const TerrainMap& map, int col, double start_margin_m) {
  Course c;
  const double y_center = (col + 0.5) * map.tile_width_m;
  c.start_m = {-start_margin_m, y_center, HeightAt(map.heightfield, -start_margin_m, y_center)};
  c.start_x_m = 0.0;
  c.finish_x_m = map.num_rows * map.tile_length_m;
  c.y_min_m = col * map.tile_width_m;
  c.y_max_m = (col + 1) * map.tile_width_m;
  return c;
}

// A family drawn with probability proportional to its weight.
const std::string& DrawFamily(const std::vector<FamilyShare>& shares, Rng& rng) {
  double total = 0.0;
  for (const auto& s : shares) total += s.proportion;
  double u = rng.Uniform(0.0, total);
  for (const auto& s : shares) {
    if (u < s.proportion) return s.family;
    u -= s.proportion;
  }
  for (auto it = shares.rbegin(); it != shares.rend(); ++it)
    if (it->proportion > 0.0) return it->family;
  return shares.back().family;
}

TerrainMap BuildCurriculum(const TerrainConfig& config) {
  const CurriculumConfig& c = config.curriculum;
  const std::vector<std::string> columns = CurriculumColumnFamilies(c);
  std::vector<TileSpec> specs;
  for (int i = 0; i < c.num_rows; ++i)
    for (int j = 0; j < c.num_cols; ++j)
      specs.push_back({columns[j], static_cast<double>(i) / c.num_rows,
                       static_cast<uint64_t>(i) * c.num_cols + j});
  TerrainMap map = Compose(config, c.num_rows, c.num_cols, specs);
  map.layout = "curriculum";
  return map;
}

TerrainMap BuildEvalRows(const TerrainConfig& config) {
  const EvalRowsConfig& e = config.eval_rows;
  struct CourseSpec {
    const EvalType* type;
    double scale;
    int realization;
    uint64_t stream_base;
  };
  std::vector<CourseSpec> courses;
  for (size_t t = 0; t < e.types.size(); ++t)
    for (double s : e.difficulty_scales)
      for (int r = 0; r < e.num_realizations; ++r)
        // The same realization of a type has the same random layout at every scale.
        courses.push_back({&e.types[t], s, r,
                           (t * e.num_realizations + r) * static_cast<uint64_t>(e.num_sections)});
  const int num_cols = static_cast<int>(courses.size());
  std::vector<TileSpec> specs(static_cast<size_t>(e.num_sections) * num_cols);
  for (int k = 0; k < e.num_sections; ++k)
    for (int j = 0; j < num_cols; ++j)
      specs[static_cast<size_t>(k) * num_cols + j] = {
          courses[j].type->family,
          e.section_difficulty.Difficulty(courses[j].type->name, courses[j].scale, k + 1,
                                          e.num_sections),
          courses[j].stream_base + k};
  TerrainMap map = Compose(config, e.num_sections, num_cols, specs);
  map.layout = "eval_rows";
  for (int j = 0; j < num_cols; ++j) {
    Course c = MakeCourse(map, j, e.start_margin_m);
    std::ostringstream name;
    name << courses[j].type->name << "_s" << courses[j].scale << "_r" << courses[j].realization;
    c.name = name.str();
    c.terrain_type = courses[j].type->name;
    c.difficulty_scale = courses[j].scale;
    c.realization = courses[j].realization;
    map.courses.push_back(c);
  }
  return map;
}

TerrainMap BuildTestMap(const TerrainConfig& config) {
  const TestMapConfig& t = config.test_map;
  // Courses (columns): the held-out ones first, then band after band.
  struct CourseSpec {
    double band_scale;  // NaN for the held-out courses
    int index;          // within its group
  };
  std::vector<CourseSpec> courses;
  for (int m = 0; m < t.num_maps; ++m) courses.push_back({std::nan(""), m});
  for (double s : t.bands.difficulty_scales)
    for (int m = 0; m < t.bands.num_maps; ++m) courses.push_back({s, m});
  const int num_cols = static_cast<int>(courses.size());
  std::vector<TileSpec> specs(static_cast<size_t>(t.num_sections) * num_cols);
  for (int j = 0; j < num_cols; ++j) {
    const CourseSpec& c = courses[j];
    const bool band = !std::isnan(c.band_scale);
    // Held-out course m: layout stream m, tile streams m * sections + k (as before bands existed).
    // Band course m at scale s: keyed by (s, m) alone, under their own purpose and above 2^40
    // for the tiles, so neither the held-out courses nor the other bands change it.
    const uint64_t band_key =
        band ? (static_cast<uint64_t>(std::llround(c.band_scale * 1000.0)) << 20) + c.index : 0;
    Rng layout = band ? MakeRng(config.seed, "test_map_band_layout", band_key)
                      : MakeRng(config.seed, "test_map_layout", static_cast<uint64_t>(c.index));
    const uint64_t stream_base = band ? (uint64_t{1} << 40) + band_key * t.num_sections
                                      : static_cast<uint64_t>(c.index) * t.num_sections;
    for (int k = 0; k < t.num_sections; ++k) {
      const std::string& family =
          DrawFamily(band && !t.bands.families.empty() ? t.bands.families : t.families, layout);
      const double d =
          band ? c.band_scale : layout.Uniform(t.difficulty_range[0], t.difficulty_range[1]);
      specs[static_cast<size_t>(k) * num_cols + j] = {family, d, stream_base + k};
    }
  }
  TerrainMap map = Compose(config, t.num_sections, num_cols, specs);
  map.layout = "test_map";
  for (int j = 0; j < num_cols; ++j) {
    const CourseSpec& spec = courses[j];
    Course c = MakeCourse(map, j, t.start_margin_m);
    if (std::isnan(spec.band_scale)) {
      c.name = "test_map_" + std::to_string(spec.index);
      c.terrain_type = "test_map";
      c.difficulty_scale = 1.0;
    } else {
      std::ostringstream name;
      name << "test_map_band_s" << spec.band_scale << "_r" << spec.index;
      c.name = name.str();
      c.terrain_type = "test_map_band";
      c.difficulty_scale = spec.band_scale;
    }
    c.realization = spec.index;
    map.courses.push_back(c);
  }
  return map;
}

}  // namespace

std::vector<std::string> CurriculumColumnFamilies(const CurriculumConfig& c) {
  std::vector<std::string> families;
  for (int j = 0; j < c.num_cols; ++j) {
    const double choice = static_cast<double>(j) / c.num_cols + 0.001;
    double cumulative = 0.0;
    std::string chosen = c.families.back().family;
    for (const auto& share : c.families) {
      cumulative += share.proportion;
      if (choice < cumulative) {
        chosen = share.family;
        break;
      }
    }
    families.push_back(chosen);
  }
  return families;
}

TerrainMap BuildTerrain(const TerrainConfig& config) {
  if (config.layout == "curriculum") return BuildCurriculum(config);
  if (config.layout == "eval_rows") return BuildEvalRows(config);
  if (config.layout == "test_map") return BuildTestMap(config);
  throw Error("layout: unknown layout '" + config.layout + "'");
}

}  // namespace mtac::terrain
