#include "terrain/terrain_file.h"

#include <cmath>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"

namespace mtac::terrain {
namespace {

// One table column: get(row) for every row of tiles or courses.
template <class T, class Rows, class F>
std::vector<T> Column(const Rows& rows, F get) {
  std::vector<T> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(get(r));
  return out;
}

template <size_t N, class Rows, class F>
std::vector<double> Flatten(const Rows& rows, F get) {
  std::vector<double> out;
  out.reserve(rows.size() * N);
  for (const auto& r : rows)
    for (double v : get(r)) out.push_back(v);
  return out;
}

}  // namespace

int TileAt(const TerrainMap& map, double x_m, double y_m) {
  if (map.tiles.empty()) return -1;
  const auto& b0 = map.tiles[0].bounds_m;
  const int row = static_cast<int>(std::floor((x_m - b0[0]) / map.tile_length_m));
  const int col = static_cast<int>(std::floor((y_m - b0[2]) / map.tile_width_m));
  if (row < 0 || row >= map.num_rows || col < 0 || col >= map.num_cols) return -1;
  return row * map.num_cols + col;
}

ArtifactHeader TerrainHeader(const std::string& config_yaml, uint64_t seed, int generator_version) {
  ArtifactHeader h{kTerrainSchema,
                   kTerrainSchemaVersion,
                   "terrain",
                   kTerrainStageVersion,
                   config_yaml,
                   seed,
                   {}};
  if (generator_version > 1)
    h.identity_yaml =
        config_yaml + "generator_version: " + std::to_string(generator_version) + "\n";
  return h;
}

int TerrainGeneratorVersion(const TerrainConfig& config) {
  return config.layout == "test_map" && !config.test_map.bands.difficulty_scales.empty() ? 2 : 1;
}

void WriteTerrainFile(const std::filesystem::path& path, const TerrainMap& map,
                      const std::string& config_yaml, uint64_t seed, int generator_version) {
  h5::Writer w(path);
  WriteProvenance(w, TerrainHeader(config_yaml, seed, generator_version));
  w.SetAttribute("/", "layout", map.layout);
  w.SetAttribute("/", "num_rows", int64_t{map.num_rows});
  w.SetAttribute("/", "num_cols", int64_t{map.num_cols});
  const Heightfield& f = map.heightfield;
  w.WriteArray("/height_m", f.height_m.data(),
               {static_cast<hsize_t>(f.nx), static_cast<hsize_t>(f.ny)});
  w.SetAttribute("/height_m", "units", "m");
  w.SetAttribute("/height_m", "frame",
                 "G (world, z up); index [ix, iy] at origin_m + (ix, iy) * cell_size_m");
  w.WriteScalar("/cell_size_m", f.cell_size_m);
  w.WriteArray("/origin_m", std::vector<double>{f.origin_x_m, f.origin_y_m});
  w.WriteScalar("/tile_length_m", map.tile_length_m);
  w.WriteScalar("/tile_width_m", map.tile_width_m);

  const auto& t = map.tiles;
  const hsize_t n = t.size();
  w.WriteArray("/tiles/row", Column<int32_t>(t, [](const Tile& x) { return x.row; }));
  w.WriteArray("/tiles/col", Column<int32_t>(t, [](const Tile& x) { return x.col; }));
  w.WriteStrings("/tiles/family", Column<std::string>(t, [](const Tile& x) { return x.family; }));
  w.WriteArray("/tiles/difficulty", Column<double>(t, [](const Tile& x) { return x.difficulty; }));
  w.WriteStrings("/tiles/parameters",
                 Column<std::string>(t, [](const Tile& x) { return x.parameters; }));
  const auto bounds = Flatten<4>(t, [](const Tile& x) { return x.bounds_m; });
  w.WriteArray("/tiles/bounds_m", bounds.data(), {n, 4});
  const auto origins = Flatten<3>(t, [](const Tile& x) { return x.origin_m; });
  w.WriteArray("/tiles/origin_m", origins.data(), {n, 3});

  const auto& c = map.courses;
  const hsize_t m = c.size();
  w.CreateGroup("/courses");
  w.WriteStrings("/courses/name", Column<std::string>(c, [](const Course& x) { return x.name; }));
  w.WriteStrings("/courses/terrain_type",
                 Column<std::string>(c, [](const Course& x) { return x.terrain_type; }));
  w.WriteArray("/courses/difficulty_scale",
               Column<double>(c, [](const Course& x) { return x.difficulty_scale; }));
  w.WriteArray("/courses/realization",
               Column<int32_t>(c, [](const Course& x) { return x.realization; }));
  const auto starts = Flatten<3>(c, [](const Course& x) { return x.start_m; });
  w.WriteArray("/courses/start_m", starts.data(), {m, 3});
  w.WriteArray("/courses/start_x_m",
               Column<double>(c, [](const Course& x) { return x.start_x_m; }));
  w.WriteArray("/courses/finish_x_m",
               Column<double>(c, [](const Course& x) { return x.finish_x_m; }));
  w.WriteArray("/courses/y_min_m", Column<double>(c, [](const Course& x) { return x.y_min_m; }));
  w.WriteArray("/courses/y_max_m", Column<double>(c, [](const Course& x) { return x.y_max_m; }));
  w.Commit();
}

TerrainMap ReadTerrainFile(const std::filesystem::path& path) {
  const h5::Reader r = h5::Reader::OpenArtifact(path, kTerrainSchema, kTerrainSchemaVersion);
  RequireComplete(r, "re-run the terrain stage");
  const auto fail = [&](const std::string& what) { throw Error(path.string() + ": " + what); };
  TerrainMap map;
  map.layout = r.GetStringAttribute("/", "layout");
  map.num_rows = static_cast<int>(r.GetIntAttribute("/", "num_rows"));
  map.num_cols = static_cast<int>(r.GetIntAttribute("/", "num_cols"));
  auto height = r.ReadArray<float>("/height_m");
  if (height.dims.size() != 2) fail("/height_m: expected a 2-D dataset (nx, ny)");
  Heightfield& f = map.heightfield;
  f.nx = static_cast<int>(height.dims[0]);
  f.ny = static_cast<int>(height.dims[1]);
  f.height_m = std::move(height.data);
  f.cell_size_m = r.ReadScalar<double>("/cell_size_m");
  const auto origin = r.ReadArray<double>("/origin_m");
  if (origin.size() != 2) fail("/origin_m: expected 2 values (x, y)");
  f.origin_x_m = origin.data[0];
  f.origin_y_m = origin.data[1];
  map.tile_length_m = r.ReadScalar<double>("/tile_length_m");
  map.tile_width_m = r.ReadScalar<double>("/tile_width_m");

  const auto rows = r.ReadArray<int32_t>("/tiles/row").data;
  const auto cols = r.ReadArray<int32_t>("/tiles/col").data;
  const auto families = r.ReadStrings("/tiles/family");
  const auto difficulty = r.ReadArray<double>("/tiles/difficulty").data;
  const auto parameters = r.ReadStrings("/tiles/parameters");
  const auto bounds = r.ReadArray<double>("/tiles/bounds_m").data;
  const auto origins = r.ReadArray<double>("/tiles/origin_m").data;
  const size_t n = rows.size();
  if (n != static_cast<size_t>(map.num_rows) * map.num_cols || cols.size() != n ||
      families.size() != n || difficulty.size() != n || parameters.size() != n ||
      bounds.size() != 4 * n || origins.size() != 3 * n)
    fail("/tiles: inconsistent table sizes (expected num_rows * num_cols rows in every column)");
  for (size_t i = 0; i < n; ++i) {
    Tile t;
    t.row = rows[i];
    t.col = cols[i];
    t.family = families[i];
    t.difficulty = difficulty[i];
    t.parameters = parameters[i];
    for (int k = 0; k < 4; ++k) t.bounds_m[k] = bounds[4 * i + k];
    for (int k = 0; k < 3; ++k) t.origin_m[k] = origins[3 * i + k];
    map.tiles.push_back(t);
  }

  const auto names = r.ReadStrings("/courses/name");
  const auto types = r.ReadStrings("/courses/terrain_type");
  const auto scales = r.ReadArray<double>("/courses/difficulty_scale").data;
  const auto realizations = r.ReadArray<int32_t>("/courses/realization").data;
  const auto starts = r.ReadArray<double>("/courses/start_m").data;
  const auto start_x = r.ReadArray<double>("/courses/start_x_m").data;
  const auto finish_x = r.ReadArray<double>("/courses/finish_x_m").data;
  const auto y_min = r.ReadArray<double>("/courses/y_min_m").data;
  const auto y_max = r.ReadArray<double>("/courses/y_max_m").data;
  const size_t m = names.size();
  if (types.size() != m || scales.size() != m || realizations.size() != m ||
      starts.size() != 3 * m || start_x.size() != m || finish_x.size() != m || y_min.size() != m ||
      y_max.size() != m)
    fail("/courses: inconsistent table sizes");
  for (size_t i = 0; i < m; ++i) {
    Course c;
    c.name = names[i];
    c.terrain_type = types[i];
    c.difficulty_scale = scales[i];
    c.realization = realizations[i];
    for (int k = 0; k < 3; ++k) c.start_m[k] = starts[3 * i + k];
    c.start_x_m = start_x[i];
    c.finish_x_m = finish_x[i];
    c.y_min_m = y_min[i];
    c.y_max_m = y_max[i];
    map.courses.push_back(c);
  }
  if (f.nx < 2 || f.ny < 2 || f.height_m.size() != static_cast<size_t>(f.nx) * f.ny)
    fail("/height_m: expected at least 2 x 2 vertices");
  return map;
}

}  // namespace mtac::terrain
