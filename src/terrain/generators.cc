#include "terrain/generators.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mtac::terrain {
namespace {

// Python's int() of a float: truncation toward zero.
int Trunc(double x) { return static_cast<int>(x); }

// Python's floor division a // b for b > 0.
int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// numpy.linspace(0, stop, n)[i].
double Linspace(double stop, int n, int i) {
  if (n == 1) return 0.0;
  const double step = stop / (n - 1);
  return i == n - 1 ? stop : i * step;
}

// A uniformly chosen element of range(start, stop, step) (Python semantics, step > 0).
int ChooseFromRange(Rng& rng, int start, int stop, int step) {
  const int count = stop > start ? (stop - start + step - 1) / step : 0;
  if (count <= 0) return start;  // numpy would raise; keep the tile generable for tiny sizes
  return start + step * static_cast<int>(rng.UniformInt(0, count - 1));
}

}  // namespace

void PyramidSloped(TileRaster& tile, double slope, double platform_size_m) {
  const int center_x = tile.width_px / 2;
  const int center_y = tile.length_px / 2;
  const int max_height =
      Trunc(slope * (tile.horizontal_scale_m / tile.vertical_scale_m) * (tile.width_px / 2.0));
  for (int x = 0; x < tile.width_px; ++x) {
    const double xx = static_cast<double>(center_x - std::abs(center_x - x)) / center_x;
    for (int y = 0; y < tile.length_px; ++y) {
      const double yy = static_cast<double>(center_y - std::abs(center_y - y)) / center_y;
      tile.at(x, y) += static_cast<int32_t>(max_height * xx * yy);
    }
  }
  const int platform = Trunc(platform_size_m / tile.horizontal_scale_m / 2);
  const int x1 = tile.width_px / 2 - platform;
  const int y1 = tile.length_px / 2 - platform;
  const int32_t corner =
      tile.at(std::clamp(x1, 0, tile.width_px - 1), std::clamp(y1, 0, tile.length_px - 1));
  const int32_t lo = std::min(corner, 0);
  const int32_t hi = std::max(corner, 0);
  for (auto& u : tile.units) u = std::clamp(u, lo, hi);
}

void RandomUniform(TileRaster& tile, Rng& rng, double min_height_m, double max_height_m,
                   double step_m, double downsampled_scale_m) {
  const int min_u = Trunc(min_height_m / tile.vertical_scale_m);
  const int max_u = Trunc(max_height_m / tile.vertical_scale_m);
  const int step_u = std::max(1, Trunc(step_m / tile.vertical_scale_m));
  // np.arange(min, max + step, step)
  std::vector<int> heights;
  for (int h = min_u; h < max_u + step_u; h += step_u) heights.push_back(h);
  const double size_x_m = tile.width_px * tile.horizontal_scale_m;
  const double size_y_m = tile.length_px * tile.horizontal_scale_m;
  const int nx = std::max(2, Trunc(size_x_m / downsampled_scale_m));
  const int ny = std::max(2, Trunc(size_y_m / downsampled_scale_m));
  std::vector<double> coarse(static_cast<size_t>(nx) * ny);
  for (auto& c : coarse)
    c = heights[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(heights.size()) - 1))];
  const double cell_x = size_x_m / (nx - 1);
  const double cell_y = size_y_m / (ny - 1);
  for (int x = 0; x < tile.width_px; ++x) {
    const double px = Linspace(size_x_m, tile.width_px, x) / cell_x;
    const int ix = std::min(static_cast<int>(px), nx - 2);
    const double tx = px - ix;
    for (int y = 0; y < tile.length_px; ++y) {
      const double py = Linspace(size_y_m, tile.length_px, y) / cell_y;
      const int iy = std::min(static_cast<int>(py), ny - 2);
      const double ty = py - iy;
      const double v =
          (1 - tx) * (1 - ty) * coarse[ix * ny + iy] + tx * (1 - ty) * coarse[(ix + 1) * ny + iy] +
          (1 - tx) * ty * coarse[ix * ny + iy + 1] + tx * ty * coarse[(ix + 1) * ny + iy + 1];
      tile.at(x, y) += static_cast<int32_t>(std::nearbyint(v));  // np.rint: half to even
    }
  }
}

void PyramidStairs(TileRaster& tile, double step_width_m, double step_height_m,
                   double platform_size_m) {
  const int step_width = Trunc(step_width_m / tile.horizontal_scale_m);
  const int step_height = Trunc(step_height_m / tile.vertical_scale_m);
  const int platform = Trunc(platform_size_m / tile.horizontal_scale_m);
  if (step_width <= 0) return;
  int height = 0;
  int start_x = 0, stop_x = tile.width_px, start_y = 0, stop_y = tile.length_px;
  while (stop_x - start_x > platform && stop_y - start_y > platform) {
    start_x += step_width;
    stop_x -= step_width;
    start_y += step_width;
    stop_y -= step_width;
    height += step_height;
    tile.Fill(start_x, stop_x, start_y, stop_y, height);
  }
}

void DiscreteObstacles(TileRaster& tile, Rng& rng, double max_height_m, double min_size_m,
                       double max_size_m, int num_rects, double platform_size_m) {
  const int max_height = Trunc(max_height_m / tile.vertical_scale_m);
  const int min_size = Trunc(min_size_m / tile.horizontal_scale_m);
  const int max_size = Trunc(max_size_m / tile.horizontal_scale_m);
  const int platform = Trunc(platform_size_m / tile.horizontal_scale_m);
  const int heights[4] = {-max_height, FloorDiv(-max_height, 2), FloorDiv(max_height, 2),
                          max_height};
  for (int r = 0; r < num_rects; ++r) {
    const int width = ChooseFromRange(rng, min_size, max_size, 4);
    const int length = ChooseFromRange(rng, min_size, max_size, 4);
    const int start_x = ChooseFromRange(rng, 0, tile.width_px - width, 4);
    const int start_y = ChooseFromRange(rng, 0, tile.length_px - length, 4);
    tile.Fill(start_x, start_x + width, start_y, start_y + length, heights[rng.UniformInt(0, 3)]);
  }
  const int x1 = (tile.width_px - platform) / 2, x2 = (tile.width_px + platform) / 2;
  const int y1 = (tile.length_px - platform) / 2, y2 = (tile.length_px + platform) / 2;
  tile.Fill(x1, x2, y1, y2, 0);
}

void SteppingStones(TileRaster& tile, Rng& rng, double stone_size_m, double stone_distance_m,
                    double max_height_m, double platform_size_m, double depth_m) {
  const int size = std::max(1, Trunc(stone_size_m / tile.horizontal_scale_m));
  const int distance = Trunc(stone_distance_m / tile.horizontal_scale_m);
  const int max_height = Trunc(max_height_m / tile.vertical_scale_m);
  const int platform = Trunc(platform_size_m / tile.horizontal_scale_m);
  const int depth = Trunc(depth_m / tile.vertical_scale_m);
  // np.arange(-max_height - 1, max_height, 1)
  const auto stone_height = [&] {
    return static_cast<int32_t>(rng.UniformInt(-max_height - 1, max_height - 1));
  };
  std::fill(tile.units.begin(), tile.units.end(), depth);
  // Rows run along the longer axis, as in terrain_utils.
  const bool rows_along_y = tile.length_px >= tile.width_px;
  const int outer_n = rows_along_y ? tile.length_px : tile.width_px;
  const int inner_n = rows_along_y ? tile.width_px : tile.length_px;
  const auto fill = [&](int inner0, int inner1, int outer0, int outer1, int32_t v) {
    if (rows_along_y)
      tile.Fill(inner0, inner1, outer0, outer1, v);
    else
      tile.Fill(outer0, outer1, inner0, inner1, v);
  };
  for (int outer = 0; outer < outer_n; outer += size + distance) {
    const int outer_stop = std::min(outer_n, outer + size);
    int inner = static_cast<int>(rng.UniformInt(0, size - 1));
    fill(0, std::max(0, inner - distance), outer, outer_stop, stone_height());
    for (; inner < inner_n; inner += size + distance)
      fill(inner, std::min(inner_n, inner + size), outer, outer_stop, stone_height());
  }
  const int x1 = (tile.width_px - platform) / 2, x2 = (tile.width_px + platform) / 2;
  const int y1 = (tile.length_px - platform) / 2, y2 = (tile.length_px + platform) / 2;
  tile.Fill(x1, x2, y1, y2, 0);
}

void Gap(TileRaster& tile, double gap_size_m, double platform_size_m) {
  const int gap = Trunc(gap_size_m / tile.horizontal_scale_m);
  const int platform = Trunc(platform_size_m / tile.horizontal_scale_m);
  // legged_gym names the first axis "length" here; for square tiles the result is the same.
  const int center_x = tile.width_px / 2, center_y = tile.length_px / 2;
  const int x1 = (tile.width_px - platform) / 2, x2 = x1 + gap;
  const int y1 = (tile.length_px - platform) / 2, y2 = y1 + gap;
  tile.Fill(center_x - x2, center_x + x2, center_y - y2, center_y + y2, -1000);
  tile.Fill(center_x - x1, center_x + x1, center_y - y1, center_y + y1, 0);
}

void Pit(TileRaster& tile, double depth_m, double platform_size_m) {
  const int depth = Trunc(depth_m / tile.vertical_scale_m);
  const int platform = Trunc(platform_size_m / tile.horizontal_scale_m / 2);
  const int x1 = tile.width_px / 2 - platform, x2 = tile.width_px / 2 + platform;
  const int y1 = tile.length_px / 2 - platform, y2 = tile.length_px / 2 + platform;
  tile.Fill(x1, x2, y1, y2, -depth);
}

}  // namespace mtac::terrain
