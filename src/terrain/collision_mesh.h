#pragma once
// The previous work's collision surface of a heightfield: legged_gym's slope-corrected triangle
// mesh (Isaac Gym terrain_utils `convert_heightfield_to_trimesh`; docs/previous_work.md,
// "Collision mesh").
//
// Vertex (ix, iy) of the mesh is the heightfield vertex (ix, iy) moved by (shift_x, shift_y) cells,
// each -1, 0 or +1: where the height jump to the +x (+y) neighbour exceeds slope_threshold x cell
// size, the lower of the two vertices moves one cell toward the higher one, so the jump becomes a
// vertical wall (a stair riser, a block side). The diagonal (+x+y) neighbour moves a vertex along
// whichever of x and y it has not already moved in. Each cell (ix, iy) holds two triangles with
// the diagonal from vertex (ix, iy) to (ix + 1, iy + 1), wound so that their normals point up (out
// of the ground): (v00, v11, v01) and (v00, v10, v11). The mesh keeps a pointer to the heightfield
// (its heights are the vertex heights) and adds 2 bytes per vertex for the shifts and 4 for a
// height bound used to skip spheres far above the ground, and 1 for a flag of moved vertices near.

#include <cstdint>
#include <vector>

#include "terrain/heightfield.h"

namespace mtac::terrain {

struct CollisionMesh {
  const Heightfield* field = nullptr;    // not owned; must outlive the mesh
  std::vector<int8_t> shift_x, shift_y;  // (nx * ny), x-major, cells
  // (nx * ny): the highest vertex height within reach_cells cells (Chebyshev) of each vertex, m.
  std::vector<float> height_bound_m;
  // (nx * ny): 1 when a moved vertex lies within reach_cells cells of the vertex. Where none
  // does, a cell's triangles stay inside the cell, and a query needs only the cells it overlaps.
  std::vector<uint8_t> moved_near;
  int reach_cells = 0;

  int index(int ix, int iy) const { return ix * field->ny + iy; }
  // World position of mesh vertex (ix, iy).
  void Vertex(int ix, int iy, double p_m[3]) const {
    const int k = index(ix, iy);
    p_m[0] = field->origin_x_m + (ix + shift_x[k]) * field->cell_size_m;
    p_m[1] = field->origin_y_m + (iy + shift_y[k]) * field->cell_size_m;
    p_m[2] = field->height_m[k];
  }
};

// Builds the mesh of `field` with legged_gym's rule. `slope_threshold` is its slope_treshold
// (0.75): a jump larger than slope_threshold x cell_size_m becomes a wall. Heights are compared
// with a 1 micrometre margin, so that on heights quantised to vertical_scale_m (5 mm) the rule is
// legged_gym's integer comparison exactly ("exceeds 15 units" at 0.1 m cells). `reach_m` is the
// largest distance from a vertex at which a query will ask for the height bound (the largest
// contact radius); height_bound_m then covers every triangle such a query can touch.
CollisionMesh BuildCollisionMesh(const Heightfield& field, double slope_threshold, double reach_m);

}  // namespace mtac::terrain
