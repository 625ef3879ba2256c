#include "terrain/families.h"

#include <sstream>

#include "core/error.h"
#include "terrain/generators.h"

namespace mtac::terrain {
namespace {

std::string Describe(std::initializer_list<std::pair<const char*, double>> values) {
  std::ostringstream s;
  bool first = true;
  for (const auto& [key, value] : values) {
    s << (first ? "" : " ") << key << "=" << value;
    first = false;
  }
  return s.str();
}

// Effective (pixel- and unit-truncated) values, so the table shows what the tile really has.
double PixelLength(double length_m, const TileRaster& t) {
  return static_cast<int>(length_m / t.horizontal_scale_m) * t.horizontal_scale_m;
}
double UnitHeight(double height_m, const TileRaster& t) {
  return static_cast<int>(height_m / t.vertical_scale_m) * t.vertical_scale_m;
}

}  // namespace

const std::vector<std::string>& FamilyNames() {
  static const std::vector<std::string> names = {"flat",
                                                 "slope_pyramid",
                                                 "slope_pit",
                                                 "rough_slope",
                                                 "bumps",
                                                 "stairs_pyramid",
                                                 "stairs_pit",
                                                 "discrete_obstacles",
                                                 "stepping_stones",
                                                 "gap",
                                                 "pit"};
  return names;
}

std::string GenerateTile(const std::string& family, double d, const FamilyParams& p, Rng& rng,
                         TileRaster& tile) {
  if (family == "flat") return "";
  if (family == "slope_pyramid" || family == "slope_pit") {
    const double slope = (family == "slope_pit" ? -1.0 : 1.0) * p.slope.slope.At(d);
    PyramidSloped(tile, slope, p.slope.platform_size_m);
    return Describe({{"slope", slope}, {"platform_size_m", p.slope.platform_size_m}});
  }
  if (family == "rough_slope") {
    const auto& r = p.rough_slope;
    const double slope = r.slope.At(d);
    PyramidSloped(tile, slope, r.platform_size_m);
    RandomUniform(tile, rng, -r.noise_height_m, r.noise_height_m, r.noise.step_m,
                  r.noise.downsampled_scale_m);
    return Describe({{"slope", slope},
                     {"platform_size_m", r.platform_size_m},
                     {"noise_height_m", UnitHeight(r.noise_height_m, tile)}});
  }
  if (family == "bumps") {
    const auto& b = p.bumps;
    const double slope = b.slope.At(d);
    const double max_height = b.max_height_m.At(d);
    if (slope != 0.0) PyramidSloped(tile, slope, b.platform_size_m);
    RandomUniform(tile, rng, -max_height, max_height, b.noise.step_m, b.noise.downsampled_scale_m);
    return Describe({{"max_height_m", UnitHeight(max_height, tile)}, {"slope", slope}});
  }
  if (family == "stairs_pyramid" || family == "stairs_pit") {
    const auto& s = p.stairs;
    const double step = (family == "stairs_pit" ? -1.0 : 1.0) * s.step_height_m.At(d);
    PyramidStairs(tile, s.step_width_m, step, s.platform_size_m);
    return Describe({{"step_height_m", UnitHeight(step, tile)},
                     {"step_width_m", PixelLength(s.step_width_m, tile)},
                     {"platform_size_m", s.platform_size_m}});
  }
  if (family == "discrete_obstacles") {
    const auto& o = p.discrete_obstacles;
    const double height = o.height_m.At(d);
    DiscreteObstacles(tile, rng, height, o.min_size_m, o.max_size_m, o.num_rects,
                      o.platform_size_m);
    return Describe({{"height_m", UnitHeight(height, tile)},
                     {"num_rects", o.num_rects},
                     {"min_size_m", o.min_size_m},
                     {"max_size_m", o.max_size_m},
                     {"platform_size_m", o.platform_size_m}});
  }
  if (family == "stepping_stones") {
    const auto& s = p.stepping_stones;
    const double size = s.size_scale_m * (s.size_offset - d);
    const double distance = d == 0.0 ? s.distance_at_zero_m : s.distance_m;
    SteppingStones(tile, rng, size, distance, s.max_height_m, s.platform_size_m, s.depth_m);
    return Describe({{"stone_size_m", PixelLength(size, tile)},
                     {"stone_distance_m", PixelLength(distance, tile)},
                     {"platform_size_m", s.platform_size_m}});
  }
  if (family == "gap") {
    const double gap = p.gap.gap_size_m.At(d);
    Gap(tile, gap, p.gap.platform_size_m);
    return Describe(
        {{"gap_size_m", PixelLength(gap, tile)}, {"platform_size_m", p.gap.platform_size_m}});
  }
  if (family == "pit") {
    const double depth = p.pit.depth_m.At(d);
    Pit(tile, depth, p.pit.platform_size_m);
    return Describe(
        {{"depth_m", UnitHeight(depth, tile)}, {"platform_size_m", p.pit.platform_size_m}});
  }
  throw Error("unknown terrain family '" + family + "'");
}

}  // namespace mtac::terrain
