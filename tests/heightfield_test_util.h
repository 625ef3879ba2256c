#pragma once
// Heightfields built in code for the tests of any module from terrain up (terrain, sim, mjsim).

#include <functional>

#include "terrain/heightfield.h"

namespace mtac::testing {

// A heightfield of nx x ny vertices at `cell_m` spacing centred on the origin, z = height(x, y).
inline terrain::Heightfield MakeField(int nx, int ny, double cell_m,
                                      const std::function<double(double, double)>& height) {
  terrain::Heightfield f;
  f.nx = nx;
  f.ny = ny;
  f.cell_size_m = cell_m;
  f.origin_x_m = -0.5 * (nx - 1) * cell_m;
  f.origin_y_m = -0.5 * (ny - 1) * cell_m;
  f.height_m.resize(static_cast<size_t>(nx) * ny);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      f.at(ix, iy) =
          static_cast<float>(height(f.origin_x_m + ix * cell_m, f.origin_y_m + iy * cell_m));
  return f;
}

}  // namespace mtac::testing
