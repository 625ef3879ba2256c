#include "terrain/terrain_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace mtac::terrain {
namespace {

std::string CheckShares(const std::vector<FamilyShare>& shares, const std::string& key,
                        bool must_sum_to_one) {
  if (shares.empty()) return key + ": expected a non-empty list of {family, proportion}";
  double sum = 0.0;
  for (const auto& s : shares) sum += s.proportion;
  if (must_sum_to_one && std::abs(sum - 1.0) > 1e-6) {
    std::ostringstream m;
    m << key << ": expected proportions summing to 1, got " << sum;
    return m.str();
  }
  if (!(sum > 0.0)) return key + ": expected at least one positive proportion";
  return "";
}

}  // namespace

std::string TerrainConfig::Validate() const {
  // In floating point: a tiny cell size must not overflow an int into a misleading message.
  const double tile_px = std::floor(raster.tile_length_m / raster.horizontal_scale_m);
  const double tile_py = std::floor(raster.tile_width_m / raster.horizontal_scale_m);
  if (tile_px < 2 || tile_py < 2)
    return "raster.tile_length_m, raster.tile_width_m: expected a tile of at least 2 x 2 cells of "
           "raster.horizontal_scale_m";
  if (tile_px > 100000 || tile_py > 100000)
    return "raster.horizontal_scale_m: expected at most 100000 cells along a tile, got " +
           std::to_string(static_cast<long long>(std::max(tile_px, tile_py)));
  if (layout == "curriculum") return CheckShares(curriculum.families, "curriculum.families", true);
  if (layout == "eval_rows") {
    if (eval_rows.types.empty()) return "eval_rows.types: expected at least one type";
    if (eval_rows.difficulty_scales.empty())
      return "eval_rows.difficulty_scales: expected at least one scale";
    if (raster.border_size_m < eval_rows.start_margin_m + 1.0)
      return "raster.border_size_m: expected at least eval_rows.start_margin_m + 1 m of flat "
             "ground before the start";
    for (const TypeFactor& f : eval_rows.section_difficulty.factors) {
      bool known = false;
      for (const EvalType& t : eval_rows.types) known |= t.name == f.type;
      if (!known)
        return "eval_rows.section_difficulty.factors: type '" + f.type +
               "' is not one of eval_rows.types";
    }
    return "";
  }
  if (raster.border_size_m < test_map.start_margin_m + 1.0)
    return "raster.border_size_m: expected at least test_map.start_margin_m + 1 m of flat ground "
           "before the start";
  if (const std::string e = CheckShares(test_map.families, "test_map.families", false); !e.empty())
    return e;
  if (test_map.bands.families.empty()) return "";
  return CheckShares(test_map.bands.families, "test_map.bands.families", false);
}

}  // namespace mtac::terrain
