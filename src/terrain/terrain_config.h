#pragma once
// Configuration of the terrain stage (configs/terrain/*.yaml). One file describes one terrain
// artifact: the raster, the layout and its section, and the family parameters.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "terrain/family_params.h"

namespace mtac::terrain {

struct RasterConfig {
  double horizontal_scale_m = 0.1;  // cell size
  double vertical_scale_m = 0.005;  // height quantum
  double tile_length_m = 8.0;       // along world x
  double tile_width_m = 8.0;        // along world y
  double border_size_m = 25.0;      // flat margin on every side
  template <class V>
  void Visit(V& v) {
    v("horizontal_scale_m", horizontal_scale_m, Check::Positive());
    v("vertical_scale_m", vertical_scale_m, Check::Positive());
    v("tile_length_m", tile_length_m, Check::Positive());
    v("tile_width_m", tile_width_m, Check::Positive());
    v("border_size_m", border_size_m, Check::NonNegative());
  }
};

// A family with its share of the columns (curricula) or its sampling weight (test maps).
struct FamilyShare {
  std::string family = "flat";
  double proportion = 1.0;
  template <class V>
  void Visit(V& v) {
    v("family", family, Check::OneOf(FamilyNames()));
    v("proportion", proportion, Check::NonNegative());
  }
  bool operator==(const FamilyShare&) const = default;
};

// Layout (a): num_rows x num_cols tiles, difficulty = row / num_rows, column j's family chosen by
// c = j / num_cols + 0.001 against the cumulative proportions (legged_gym's rule).
struct CurriculumConfig {
  int num_rows = 10;
  int num_cols = 10;
  std::vector<FamilyShare> families = {{"flat", 1.0}};
  template <class V>
  void Visit(V& v) {
    v("num_rows", num_rows, Check::Range(1, 100));
    v("num_cols", num_cols, Check::Range(1, 100));
    v("families", families);
  }
};

// One evaluation terrain type: a name used by sweeps and reports, and the family it is made of.
struct EvalType {
  std::string name = "stairs";
  std::string family = "stairs_pyramid";
  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("family", family, Check::OneOf(FamilyNames()));
  }
};

// A difficulty factor for the sections of one evaluation type (the release's stairs test: 0.5).
struct TypeFactor {
  std::string type;  // an eval_rows.types name
  double factor = 1.0;
  template <class V>
  void Visit(V& v) {
    v("type", type);
    v("factor", factor, Check::NonNegative());
  }
  bool operator==(const TypeFactor&) const = default;
};

// How a row's section difficulties follow from its scale s (docs/evaluation.md, "Protocols"):
//  - "mtac": section k = 1..n has s k / n, so the last section is at s;
//  - "release": section k has s (k - 1) / n, the MTAC authors' test row (one row of tiles at
//    d = i / num_cols, i = 0..n - 1); the last section is at s (n - 1) / n.
// Then multiplied by the type's factor, if `factors` names it. Left out of stored configs when it
// is the mtac rule without factors (every terrain made before it).
struct SectionDifficultyConfig {
  std::string rule = "mtac";
  std::vector<TypeFactor> factors;
  template <class V>
  void Visit(V& v) {
    v("rule", rule, Check::OneOf({"mtac", "release"}));
    v("factors", factors);
  }
  bool operator==(const SectionDifficultyConfig&) const = default;
  // The difficulty of section k (1-based) of n for a row of `type` at scale s.
  double Difficulty(const std::string& type, double s, int k, int n) const {
    double factor = 1.0;
    for (const TypeFactor& f : factors)
      if (f.type == type) factor = f.factor;
    return factor * s * (rule == "release" ? k - 1 : k) / n;
  }
};

// Layout (c): for each type, scale s and realization, a 1 x num_sections row whose k-th section
// has the difficulty of section_difficulty (by default s * k / num_sections, k = 1..num_sections).
// Rows are stacked along y.
struct EvalRowsConfig {
  std::vector<EvalType> types = {
      {"stairs", "stairs_pyramid"}, {"bumpy", "bumps"}, {"steps", "discrete_obstacles"}};
  std::vector<double> difficulty_scales = {0.5, 1.0};
  int num_sections = 5;
  int num_realizations = 1;     // copies of each row with different random streams
  double start_margin_m = 2.0;  // the robot starts this far before section 1
  SectionDifficultyConfig section_difficulty;
  template <class V>
  void Visit(V& v) {
    v("types", types);
    v("difficulty_scales", difficulty_scales, Check::NonNegative());
    v("num_sections", num_sections, Check::Range(1, 100));
    v("num_realizations", num_realizations, Check::Range(1, 100));
    v("start_margin_m", start_margin_m, Check::Positive());
    v("section_difficulty", section_difficulty, Check::OmittedAtDefault());
  }
};

// Difficulty bands of the test map: for each scale s, num_maps more courses whose sections all
// have difficulty s, families drawn from `families` by weight; course terrain_type
// "test_map_band", difficulty_scale s.
struct TestMapBandsConfig {
  std::vector<double> difficulty_scales;
  int num_maps = 24;
  std::vector<FamilyShare> families;  // empty: test_map.families
  template <class V>
  void Visit(V& v) {
    v("difficulty_scales", difficulty_scales, Check::Range(0.0, 1.0));
    v("num_maps", num_maps, Check::Range(1, 100));
    v("families", families);
  }
  bool operator==(const TestMapBandsConfig&) const = default;
};

// Layout (d): num_maps courses, each of num_sections tiles with families drawn by weight and
// difficulties uniform in difficulty_range; start before the first section, goal after the last.
// Optional difficulty bands add courses of one difficulty each.
struct TestMapConfig {
  int num_maps = 4;
  int num_sections = 6;
  std::vector<FamilyShare> families = {
      {"bumps", 1.0}, {"stairs_pyramid", 0.5}, {"stairs_pit", 0.5}, {"discrete_obstacles", 1.0}};
  std::array<double, 2> difficulty_range = {0.2, 0.8};
  double start_margin_m = 2.0;
  TestMapBandsConfig bands;
  template <class V>
  void Visit(V& v) {
    v("num_maps", num_maps, Check::Range(1, 100));
    v("num_sections", num_sections, Check::Range(1, 100));
    v("families", families);
    v("difficulty_range", difficulty_range, Check::Range(0.0, 1.0).MinMax());
    v("start_margin_m", start_margin_m, Check::Positive());
    v("bands", bands, Check::OmittedAtDefault());  // added 2026-12-17
  }
};

struct TerrainConfig {
  uint64_t seed = 1;
  std::string layout = "curriculum";
  RasterConfig raster;
  CurriculumConfig curriculum;
  EvalRowsConfig eval_rows;
  TestMapConfig test_map;
  FamilyParams family_params;

  template <class V>
  void Visit(V& v) {
    v("seed", seed);
    v("layout", layout, Check::OneOf({"curriculum", "eval_rows", "test_map"}));
    v("raster", raster);
    v("curriculum", curriculum);
    v("eval_rows", eval_rows);
    v("test_map", test_map);
    v("family_params", family_params);
  }
  // Cross-field checks; "" when valid.
  std::string Validate() const;
};

}  // namespace mtac::terrain
