#pragma once
// A regular-grid heightfield in the world frame G (z up, SI units).
//
// Vertex (ix, iy) sits at world point (origin_x_m + ix * cell_size_m, origin_y_m + iy *
// cell_size_m) with height height_m[ix * ny + iy] (x-major, as the HDF5 dataset /height_m of shape
// (nx, ny)). Between vertices the surface is bilinear. Outside the grid the edge heights continue.

#include <cstddef>
#include <vector>

namespace mtac::terrain {

struct Heightfield {
  int nx = 0;                   // vertices along world x
  int ny = 0;                   // vertices along world y
  double cell_size_m = 0.1;     // vertex spacing, m
  double origin_x_m = 0.0;      // world x of vertex (0, 0), m
  double origin_y_m = 0.0;      // world y of vertex (0, 0), m
  std::vector<float> height_m;  // (nx * ny), x-major, m

  float at(int ix, int iy) const { return height_m[static_cast<size_t>(ix) * ny + iy]; }
  float& at(int ix, int iy) { return height_m[static_cast<size_t>(ix) * ny + iy]; }
  double x_max_m() const { return origin_x_m + (nx - 1) * cell_size_m; }
  double y_max_m() const { return origin_y_m + (ny - 1) * cell_size_m; }
};

// Surface height (m) at world (x, y), bilinear between vertices, clamped at the edges.
double HeightAt(const Heightfield& field, double x_m, double y_m);

// Surface height and its gradient dz/dx, dz/dy at world (x, y) (bilinear patch derivative).
struct HeightSample {
  double height_m = 0.0;
  double dz_dx = 0.0;
  double dz_dy = 0.0;
};
HeightSample SampleHeight(const Heightfield& field, double x_m, double y_m);

// The height a legged_gym height measurement reads at world (x, y) (docs/previous_work.md,
// section 1.8): the cell's vertex (i, j) = floor of the grid coordinates, clamped to
// [0, n - 2], and the lowest of the vertices (i, j), (i + 1, j) and (i, j + 1). Not the surface:
// near a riser it reads the lower step up to one cell past the edge.
double MeasuredHeightAt(const Heightfield& field, double x_m, double y_m);

}  // namespace mtac::terrain
