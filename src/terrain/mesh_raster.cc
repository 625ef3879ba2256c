#include "terrain/mesh_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace mtac::terrain {
namespace {

// Writes the triangle (a, b, c) into every sample of `out` inside its xy projection.
void RasterTriangle(const double a[3], const double b[3], const double c[3], Heightfield& out) {
  const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  if (std::abs(det) < 1e-12) return;  // a vertical wall: its edges belong to its neighbours
  const double h = out.cell_size_m;
  const auto range = [&](double lo, double hi, double origin, int n, int& i0, int& i1) {
    i0 = std::max(0, static_cast<int>(std::ceil((lo - origin) / h - 1e-9)));
    i1 = std::min(n - 1, static_cast<int>(std::floor((hi - origin) / h + 1e-9)));
  };
  int ix0, ix1, iy0, iy1;
  range(std::min({a[0], b[0], c[0]}), std::max({a[0], b[0], c[0]}), out.origin_x_m, out.nx, ix0,
        ix1);
  range(std::min({a[1], b[1], c[1]}), std::max({a[1], b[1], c[1]}), out.origin_y_m, out.ny, iy0,
        iy1);
  constexpr double kEdge = -1e-9;  // samples on an edge belong to both triangles
  for (int ix = ix0; ix <= ix1; ++ix)
    for (int iy = iy0; iy <= iy1; ++iy) {
      const double x = out.origin_x_m + ix * h, y = out.origin_y_m + iy * h;
      const double u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
      const double v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
      if (u < kEdge || v < kEdge || u + v > 1.0 - kEdge) continue;
      const double z = a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]);
      float& sample = out.at(ix, iy);
      sample = std::max(sample, static_cast<float>(z));
    }
}

}  // namespace

Heightfield RasterizeCollisionMesh(const CollisionMesh& mesh, double x0_m, double y0_m, double x1_m,
                                   double y1_m, double spacing_m) {
  const Heightfield& f = *mesh.field;
  ThrowUnless(spacing_m > 0.0,
              "mesh raster: expected a positive spacing, got " + std::to_string(spacing_m));
  const double xmax = f.origin_x_m + (f.nx - 1) * f.cell_size_m,
               ymax = f.origin_y_m + (f.ny - 1) * f.cell_size_m;
  x0_m = std::clamp(x0_m, f.origin_x_m, xmax), x1_m = std::clamp(x1_m, f.origin_x_m, xmax);
  y0_m = std::clamp(y0_m, f.origin_y_m, ymax), y1_m = std::clamp(y1_m, f.origin_y_m, ymax);
  Heightfield out;
  out.cell_size_m = spacing_m;
  out.origin_x_m = x0_m;
  out.origin_y_m = y0_m;
  const double nx = std::floor((x1_m - x0_m) / spacing_m + 1e-9) + 1,
               ny = std::floor((y1_m - y0_m) / spacing_m + 1e-9) + 1;
  ThrowUnless(nx >= 2 && ny >= 2 && nx * ny <= 1e8,
              "mesh raster: expected a grid of 2 x 2 to 1e8 samples, got " +
                  std::to_string(static_cast<long long>(nx)) + " x " +
                  std::to_string(static_cast<long long>(ny)));
  out.nx = static_cast<int>(nx), out.ny = static_cast<int>(ny);
  out.height_m.assign(static_cast<size_t>(out.nx) * out.ny,
                      -std::numeric_limits<float>::infinity());
  // The mesh cells whose (shifted, at most one cell) triangles can reach the grid.
  const auto cell = [&](double v, double origin) {
    return static_cast<int>(std::floor((v - origin) / f.cell_size_m));
  };
  const int cx0 = std::max(0, cell(x0_m, f.origin_x_m) - 2),
            cx1 = std::min(f.nx - 2, cell(x1_m, f.origin_x_m) + 2),
            cy0 = std::max(0, cell(y0_m, f.origin_y_m) - 2),
            cy1 = std::min(f.ny - 2, cell(y1_m, f.origin_y_m) + 2);
  double v00[3], v10[3], v01[3], v11[3];
  for (int ix = cx0; ix <= cx1; ++ix)
    for (int iy = cy0; iy <= cy1; ++iy) {
      mesh.Vertex(ix, iy, v00);
      mesh.Vertex(ix + 1, iy, v10);
      mesh.Vertex(ix, iy + 1, v01);
      mesh.Vertex(ix + 1, iy + 1, v11);
      RasterTriangle(v00, v11, v01, out);
      RasterTriangle(v00, v10, v11, out);
    }
  // A sample no triangle covers (none inside the mesh: its triangles tile the plane) takes the
  // heightfield's own bilinear height.
  for (int ix = 0; ix < out.nx; ++ix)
    for (int iy = 0; iy < out.ny; ++iy)
      if (!std::isfinite(out.at(ix, iy)))
        out.at(ix, iy) = static_cast<float>(
            HeightAt(f, out.origin_x_m + ix * spacing_m, out.origin_y_m + iy * spacing_m));
  return out;
}

}  // namespace mtac::terrain
