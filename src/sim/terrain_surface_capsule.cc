// TerrainSurface::TouchCapsule: a capsule against the trimesh surface as a capsule
// (docs/simulation.md, "Capsules"). A capsule is the union of the spheres of radius r centred on
// its segment, so it touches the mesh where the distance from the segment to the mesh has a
// local minimum below r. At an end of the segment that is the end sphere's own touches. Inside
// it, a minimum lies where the segment passes closest to a mesh edge (a riser nose, a block's
// rim, a ridge of bumpy ground): the distance to a face varies linearly along the segment and has
// no minimum inside it, and an edge's vertices are edge points. So the candidates are the closest
// points between the segment and each mesh edge within reach, and each is kept when it is a
// minimum of the distance to the whole mesh along the segment.

#include <algorithm>
#include <cmath>

#include "sim/terrain_surface.h"
#include "sim/triangle_distance.h"

namespace mtac::sim {
namespace {

// An interior point of the segment closest to some mesh edge.
struct Candidate {
  double s = 0.0;  // parameter along the segment, (0, 1)
  double distance_m = 0.0;
};
constexpr int kMaxCandidates = 8;
// The probes of the minimum test lie this far along the segment on either side, m.
constexpr double kProbe_m = 0.002;
// Depth changes below this along a probe are a plateau (the inside of a flat line contact), m.
constexpr double kPlateau_m = 1e-7;
// Touches whose normals are closer than this angle (30 degrees) and whose surface points are
// within one radius are one patch (terrain_surface.cc uses the same angle for one sphere).
constexpr double kPatchCos = 0.8660254037844387;

// Keeps the nearest candidate per stretch of one radius along the segment, at most
// kMaxCandidates, the nearest ones.
void AddCandidate(const Candidate& c, double length_m, double radius_m,
                  std::array<Candidate, kMaxCandidates>& cand, int& num) {
  for (int k = 0; k < num; ++k) {
    if (std::abs(cand[k].s - c.s) * length_m < radius_m) {
      if (c.distance_m < cand[k].distance_m) cand[k] = c;
      return;
    }
  }
  if (num < kMaxCandidates) {
    cand[num++] = c;
    return;
  }
  int farthest = 0;
  for (int k = 1; k < num; ++k)
    if (cand[k].distance_m > cand[farthest].distance_m) farthest = k;
  if (c.distance_m < cand[farthest].distance_m) cand[farthest] = c;
}

Vec3 SurfacePoint(const CapsuleTouch& t, double radius_m) {
  return t.centre_G - (radius_m - t.contact.penetration_m) * t.contact.normal_G;
}

}  // namespace

SurfaceContact TerrainSurface::DeepestTouch(const Vec3& c_G, double radius_m) const {
  SphereContacts touch;
  const int n = Touch(c_G, radius_m, touch);
  SurfaceContact best;
  best.penetration_m = 0.0;
  for (int k = 0; k < n; ++k)
    if (touch[k].penetration_m > best.penetration_m) best = touch[k];
  return best;
}

int TerrainSurface::TouchCapsule(const Vec3& a_G, const Vec3& b_G, double r,
                                 CapsuleContacts& out) const {
  int found = 0;
  SphereContacts touch;
  for (int part = CapsuleTouch::kEndA; part <= CapsuleTouch::kEndB; ++part) {
    const Vec3& c = part == CapsuleTouch::kEndA ? a_G : b_G;
    const int n = Touch(c, r, touch);
    for (int k = 0; k < n; ++k) out[found++] = {touch[k], c, part};
  }
  const Vec3 axis = b_G - a_G;
  const double length = axis.norm();
  if (!trimesh_ || !(length > 2.0 * kProbe_m)) return found;
  const Vec3 unit = axis / length;

  // 1. Candidates: the segment's closest points to the mesh edges within reach, inside it. The
  // cells its footprint overlaps, one more on each side for vertices moved by the slope
  // correction (a vertex moves at most one cell).
  const terrain::Heightfield& f = *field_;
  const double cell = f.cell_size_m;
  const double z_low = std::min(a_G.z(), b_G.z()) - r;
  const auto cell_range = [&](double lo, double hi, double origin, int n_cells, int& c0, int& c1) {
    c0 = std::max(0, static_cast<int>(std::floor((lo - r - origin) / cell)) - 1);
    c1 = std::min(n_cells - 2, static_cast<int>(std::floor((hi + r - origin) / cell)) + 1);
  };
  int i0, i1, j0, j1;
  cell_range(std::min(a_G.x(), b_G.x()), std::max(a_G.x(), b_G.x()), f.origin_x_m, f.nx, i0, i1);
  cell_range(std::min(a_G.y(), b_G.y()), std::max(a_G.y(), b_G.y()), f.origin_y_m, f.ny, j0, j1);
  std::array<Candidate, kMaxCandidates> cand;
  int num = 0;
  double p[4][3];
  for (int i = i0; i <= i1; ++i) {
    for (int j = j0; j <= j1; ++j) {
      const float z_cell =
          std::max({f.at(i, j), f.at(i + 1, j), f.at(i, j + 1), f.at(i + 1, j + 1)});
      if (z_cell < z_low) continue;  // the whole cell is out of reach below
      mesh_.Vertex(i, j, p[0]);
      mesh_.Vertex(i + 1, j, p[1]);
      mesh_.Vertex(i, j + 1, p[2]);
      mesh_.Vertex(i + 1, j + 1, p[3]);
      const Vec3 v00(p[0][0], p[0][1], p[0][2]), v10(p[1][0], p[1][1], p[1][2]);
      const Vec3 v01(p[2][0], p[2][1], p[2][2]), v11(p[3][0], p[3][1], p[3][2]);
      // The cell's own edges: its lower and left sides and its diagonal; the upper and right
      // sides belong to the next cells, except at the end of the range.
      const Vec3* edges[5][2] = {
          {&v00, &v10}, {&v00, &v01}, {&v00, &v11}, {&v10, &v11}, {&v01, &v11}};
      for (int e = 0; e < 5; ++e) {
        if (e == 3 && i != i1) continue;
        if (e == 4 && j != j1) continue;
        const SegmentClosest q = ClosestPointsOfSegments(a_G, b_G, *edges[e][0], *edges[e][1]);
        const double d = (q.c1 - q.c2).norm();
        if (!(d < r)) continue;
        if (q.s * length < kProbe_m || (1.0 - q.s) * length < kProbe_m) continue;  // an end's
        AddCandidate({q.s, d}, length, r, cand, num);
      }
    }
  }
  for (int k = 1; k < num; ++k)  // nearest first
    for (int j = k; j > 0 && cand[j].distance_m < cand[j - 1].distance_m; --j)
      std::swap(cand[j], cand[j - 1]);

  // 2. Keep the minima: the sphere there touches deepest of its neighbourhood along the segment,
  // strictly on at least one side (a line contact's first or last point, not its inside). A
  // centre under the surface is pushed out there whatever its neighbours (never through).
  const int first_interior = found;
  std::array<double, kMaxContactsPerSphere> s_of{};
  for (int k = 0; k < num && found - first_interior < kMaxContactsPerSphere; ++k) {
    const Vec3 c = a_G + cand[k].s * axis;
    const SurfaceContact t = DeepestTouch(c, r);
    const double pen = t.penetration_m;
    if (!(pen > 0.0)) continue;
    if (pen < r) {
      const double before = DeepestTouch(c - kProbe_m * unit, r).penetration_m;
      const double after = DeepestTouch(c + kProbe_m * unit, r).penetration_m;
      const bool minimum = before <= pen + kPlateau_m && after <= pen + kPlateau_m &&
                           (before < pen - kPlateau_m || after < pen - kPlateau_m);
      if (!minimum) continue;
    }
    const CapsuleTouch next{t, c, CapsuleTouch::kInterior};
    bool own_patch = true;
    for (int o = 0; o < found && own_patch; ++o)
      own_patch = out[o].contact.normal_G.dot(t.normal_G) < kPatchCos ||
                  (SurfacePoint(out[o], r) - SurfacePoint(next, r)).norm() >= r;
    if (!own_patch) continue;
    s_of[found - first_interior] = cand[k].s;
    out[found++] = next;
  }
  // Interior touches in order along the segment: the k-th keeps its meaning from step to step
  // (the contact operator cached for its slot, physics_step.cc).
  for (int k = first_interior + 1; k < found; ++k)
    for (int j = k; j > first_interior && s_of[j - first_interior] < s_of[j - 1 - first_interior];
         --j) {
      std::swap(out[j], out[j - 1]);
      std::swap(s_of[j - first_interior], s_of[j - 1 - first_interior]);
    }
  return found;
}

}  // namespace mtac::sim
