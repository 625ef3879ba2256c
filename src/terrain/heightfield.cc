#include "terrain/heightfield.h"

#include <algorithm>
#include <cmath>

namespace mtac::terrain {
namespace {

// Cell index and fraction along one axis, clamped to the grid.
void Locate(double coord_m, double origin_m, double cell_m, int n, int& i, double& t) {
  const double u = (coord_m - origin_m) / cell_m;
  if (!(u > 0.0)) {  // also NaN: a robot whose state blew up must not read outside the grid
    i = 0;
    t = 0.0;
  } else if (u >= n - 1) {
    i = std::max(n - 2, 0);
    t = n > 1 ? 1.0 : 0.0;
  } else {
    i = static_cast<int>(u);
    t = u - i;
  }
}

}  // namespace

HeightSample SampleHeight(const Heightfield& f, double x_m, double y_m) {
  int ix = 0, iy = 0;
  double tx = 0.0, ty = 0.0;
  Locate(x_m, f.origin_x_m, f.cell_size_m, f.nx, ix, tx);
  Locate(y_m, f.origin_y_m, f.cell_size_m, f.ny, iy, ty);
  const int jx = std::min(ix + 1, f.nx - 1);
  const int jy = std::min(iy + 1, f.ny - 1);
  const double h00 = f.at(ix, iy), h10 = f.at(jx, iy), h01 = f.at(ix, jy), h11 = f.at(jx, jy);
  HeightSample s;
  s.height_m =
      (1 - tx) * (1 - ty) * h00 + tx * (1 - ty) * h10 + (1 - tx) * ty * h01 + tx * ty * h11;
  // Outside the grid the surface is flat in the clamped direction.
  const double u = (x_m - f.origin_x_m) / f.cell_size_m;
  const double v = (y_m - f.origin_y_m) / f.cell_size_m;
  const bool inside_x = u > 0.0 && u < f.nx - 1;
  const bool inside_y = v > 0.0 && v < f.ny - 1;
  s.dz_dx = inside_x ? ((1 - ty) * (h10 - h00) + ty * (h11 - h01)) / f.cell_size_m : 0.0;
  s.dz_dy = inside_y ? ((1 - tx) * (h01 - h00) + tx * (h11 - h10)) / f.cell_size_m : 0.0;
  return s;
}

double HeightAt(const Heightfield& field, double x_m, double y_m) {
  return SampleHeight(field, x_m, y_m).height_m;
}

double MeasuredHeightAt(const Heightfield& f, double x_m, double y_m) {
  const auto index = [](double coord_m, double origin_m, double cell_m, int n) {
    const double u = std::floor((coord_m - origin_m) / cell_m);
    // NaN and far outside: the nearest edge cell, as legged_gym's clip.
    if (!(u > 0.0)) return 0;
    return static_cast<int>(std::min(u, static_cast<double>(std::max(n - 2, 0))));
  };
  const int i = index(x_m, f.origin_x_m, f.cell_size_m, f.nx);
  const int j = index(y_m, f.origin_y_m, f.cell_size_m, f.ny);
  const int i1 = std::min(i + 1, f.nx - 1), j1 = std::min(j + 1, f.ny - 1);
  return std::min({static_cast<double>(f.at(i, j)), static_cast<double>(f.at(i1, j)),
                   static_cast<double>(f.at(i, j1))});
}

}  // namespace mtac::terrain
