#include "terrain/collision_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mtac::terrain {
namespace {

// Sliding maximum over [i - r, i + r] (clipped) along one axis of an x-major (nx, ny) grid.
template <class T>
void SlidingMax(const std::vector<T>& in, int nx, int ny, int r, bool along_x,
                std::vector<T>& out) {
  out.resize(in.size());
  const int n = along_x ? nx : ny, lines = along_x ? ny : nx;
  for (int line = 0; line < lines; ++line) {
    auto at = [&](int i) -> size_t {
      return along_x ? static_cast<size_t>(i) * ny + line : static_cast<size_t>(line) * ny + i;
    };
    for (int i = 0; i < n; ++i) {
      T m = in[at(i)];
      for (int k = std::max(0, i - r); k <= std::min(n - 1, i + r); ++k) m = std::max(m, in[at(k)]);
      out[at(i)] = m;
    }
  }
}

}  // namespace

CollisionMesh BuildCollisionMesh(const Heightfield& field, double slope_threshold, double reach_m) {
  if (field.nx < 2 || field.ny < 2)
    throw std::invalid_argument(
        "collision mesh: expected a heightfield of at least 2 x 2 vertices");
  CollisionMesh mesh;
  mesh.field = &field;
  const int nx = field.nx, ny = field.ny;
  const size_t n = static_cast<size_t>(nx) * ny;
  mesh.shift_x.assign(n, 0);
  mesh.shift_y.assign(n, 0);
  // legged_gym compares integer height units with "> slope_threshold * horizontal / vertical".
  const double jump_m = slope_threshold * field.cell_size_m + 1e-6;
  auto rises = [&](int ix, int iy, int jx, int jy) {  // neighbour (jx, jy) higher by a wall?
    return static_cast<double>(field.at(jx, jy)) - field.at(ix, iy) > jump_m;
  };
  for (int ix = 0; ix < nx; ++ix) {
    for (int iy = 0; iy < ny; ++iy) {
      int move_x = 0, move_y = 0, move_corner = 0;
      if (ix + 1 < nx && rises(ix, iy, ix + 1, iy)) ++move_x;
      if (ix > 0 && rises(ix, iy, ix - 1, iy)) --move_x;
      if (iy + 1 < ny && rises(ix, iy, ix, iy + 1)) ++move_y;
      if (iy > 0 && rises(ix, iy, ix, iy - 1)) --move_y;
      if (ix + 1 < nx && iy + 1 < ny && rises(ix, iy, ix + 1, iy + 1)) ++move_corner;
      if (ix > 0 && iy > 0 && rises(ix, iy, ix - 1, iy - 1)) --move_corner;
      const size_t k = static_cast<size_t>(ix) * ny + iy;
      mesh.shift_x[k] = static_cast<int8_t>(move_x + (move_x == 0 ? move_corner : 0));
      mesh.shift_y[k] = static_cast<int8_t>(move_y + (move_y == 0 ? move_corner : 0));
    }
  }
  // A query at most reach_m from a vertex touches triangles of cells up to ceil(reach / cell) + 1
  // cells away, whose vertices (shifted by at most one cell) lie up to one cell further.
  mesh.reach_cells = static_cast<int>(std::ceil(reach_m / field.cell_size_m)) + 2;
  std::vector<float> along_x;
  SlidingMax(field.height_m, nx, ny, mesh.reach_cells, true, along_x);
  SlidingMax(along_x, nx, ny, mesh.reach_cells, false, mesh.height_bound_m);
  std::vector<uint8_t> moved(n), moved_x;
  for (size_t k = 0; k < n; ++k) moved[k] = mesh.shift_x[k] != 0 || mesh.shift_y[k] != 0;
  SlidingMax(moved, nx, ny, mesh.reach_cells, true, moved_x);
  SlidingMax(moved_x, nx, ny, mesh.reach_cells, false, mesh.moved_near);
  return mesh;
}

}  // namespace mtac::terrain
