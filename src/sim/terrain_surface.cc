#include "sim/terrain_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/triangle_distance.h"

namespace mtac::sim {
namespace {

// A triangle of the mesh within a sphere's radius: its closest point to the centre and geometry.
struct Candidate {
  Vec3 point, a, b, c, face_normal;
  double distance_m;
  TriangleFeature feature;
};
constexpr int kMaxCandidates = 32;

// Position tolerance for "the same point" and "on that triangle", m.
constexpr double kSamePoint_m = 1e-9;
// Touches of one sphere whose normals are closer than this angle (30 degrees) are one contact.
constexpr double kPatchCos = 0.8660254037844387;

// Unit normal of triangle (a, b, c) by its winding; zero when degenerate (the same relative test
// as ClosestPointOnTriangle's, which treats such a triangle as its edges).
Vec3 FaceNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
  if (!(n.squaredNorm() > 1e-24 * ab.squaredNorm() * ac.squaredNorm())) return Vec3::Zero();
  return n.normalized();
}

// A usable unit normal for a touch at distance d from the centre: from the surface point to the
// centre (`away`), else the face normal, else up.
Vec3 TouchNormal(const Vec3& away, double d, const Vec3& face_normal) {
  if (d > 1e-12) return away / d;
  return face_normal.squaredNorm() > 0.5 ? face_normal : Vec3::UnitZ();
}

// Height of the plane of (a, b, c) at (x, y) when (x, y) lies in the triangle's projection onto
// the xy plane (boundary included); NaN otherwise or when the projection has no area (a wall).
double HeightAbove(const Vec3& a, const Vec3& b, const Vec3& c, double x, double y) {
  const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (std::abs(area2) < 1e-14) return std::numeric_limits<double>::quiet_NaN();
  const double wb = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / area2;
  const double wc = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / area2;
  const double eps = 1e-12;
  if (wb < -eps || wc < -eps || wb + wc > 1.0 + eps)
    return std::numeric_limits<double>::quiet_NaN();
  return a.z() + wb * (b.z() - a.z()) + wc * (c.z() - a.z());
}

}  // namespace

TerrainSurface::TerrainSurface(const terrain::Heightfield& field, const ContactConfig& contact,
                               double max_radius_m)
    : field_(&field), trimesh_(contact.terrain_surface == "trimesh") {
  if (trimesh_)
    mesh_ = terrain::BuildCollisionMesh(field, contact.trimesh_slope_threshold, max_radius_m);
}

int TerrainSurface::Touch(const Vec3& c_G, double radius_m, SphereContacts& out) const {
  return trimesh_ ? TouchMesh(c_G, radius_m, out) : TouchBilinear(c_G, radius_m, out);
}

int TerrainSurface::TouchBilinear(const Vec3& c_G, double radius_m, SphereContacts& out) const {
  const terrain::HeightSample h = terrain::SampleHeight(*field_, c_G.x(), c_G.y());
  const Vec3 n = Vec3(-h.dz_dx, -h.dz_dy, 1.0).normalized();
  const double pen = radius_m - (c_G.z() - h.height_m) * n.z();
  if (!(pen > 0.0)) return 0;
  out[0] = {n, pen};
  return 1;
}

int TerrainSurface::TouchMesh(const Vec3& c_G, double r, SphereContacts& out) const {
  const terrain::Heightfield& f = *field_;
  const double cell = f.cell_size_m;
  const double u = (c_G.x() - f.origin_x_m) / cell, v = (c_G.y() - f.origin_y_m) / cell;
  // The outermost ring of cells (and NaN) continues the bilinear surface, as beyond the grid.
  if (!(u >= 1.0 && u <= f.nx - 2 && v >= 1.0 && v <= f.ny - 2)) return TouchBilinear(c_G, r, out);
  const int home = mesh_.index(static_cast<int>(u), static_cast<int>(v));
  if (c_G.z() - r > mesh_.height_bound_m[home]) return 0;
  // The cells the sphere's footprint overlaps; where vertices moved nearby, also one more on each
  // side: cell (i, j)'s triangles lie within x_(i-1) .. x_(i+2) (a vertex moves one cell), so
  // cell i reaches x >= c.x - r only if i > u - r / cell - 2, and x <= c.x + r only if
  // i <= u + r / cell + 1.
  const int grow = mesh_.moved_near[home] ? 1 : 0;
  const int i0 = std::max(0, static_cast<int>(std::floor(u - r / cell)) - grow);
  const int i1 = std::min(f.nx - 2, static_cast<int>(std::floor(u + r / cell)) + grow);
  const int j0 = std::max(0, static_cast<int>(std::floor(v - r / cell)) - grow);
  const int j1 = std::min(f.ny - 2, static_cast<int>(std::floor(v + r / cell)) + grow);
  std::array<Candidate, kMaxCandidates> cand;
  int num = 0;
  double height_above = -std::numeric_limits<double>::infinity();  // mesh height over the centre
  Vec3 normal_above = Vec3::UnitZ();
  const double r2 = r * r;
  double p[4][3];
  for (int i = i0; i <= i1; ++i) {
    for (int j = j0; j <= j1; ++j) {
      const float z_cell =
          std::max({f.at(i, j), f.at(i + 1, j), f.at(i, j + 1), f.at(i + 1, j + 1)});
      if (z_cell < c_G.z() - r) continue;  // the whole cell is out of reach below
      mesh_.Vertex(i, j, p[0]);
      mesh_.Vertex(i + 1, j, p[1]);
      mesh_.Vertex(i, j + 1, p[2]);
      mesh_.Vertex(i + 1, j + 1, p[3]);
      double x_lo = p[0][0], x_hi = p[0][0], y_lo = p[0][1], y_hi = p[0][1];
      for (int k = 1; k < 4; ++k) {
        x_lo = std::min(x_lo, p[k][0]), x_hi = std::max(x_hi, p[k][0]);
        y_lo = std::min(y_lo, p[k][1]), y_hi = std::max(y_hi, p[k][1]);
      }
      const double dx = std::max({x_lo - c_G.x(), 0.0, c_G.x() - x_hi});
      const double dy = std::max({y_lo - c_G.y(), 0.0, c_G.y() - y_hi});
      if (dx * dx + dy * dy > r2) continue;  // out of reach sideways
      const Vec3 v00(p[0][0], p[0][1], p[0][2]), v10(p[1][0], p[1][1], p[1][2]);
      const Vec3 v01(p[2][0], p[2][1], p[2][2]), v11(p[3][0], p[3][1], p[3][2]);
      const Vec3* tri[2][3] = {{&v00, &v11, &v01}, {&v00, &v10, &v11}};
      // The mesh height over the centre matters only where a cell rises above it.
      const bool may_cover = z_cell > c_G.z() && x_lo <= c_G.x() && c_G.x() <= x_hi &&
                             y_lo <= c_G.y() && c_G.y() <= y_hi;
      for (const auto& t : tri) {
        const Vec3 &a = *t[0], &b = *t[1], &c = *t[2];
        if (may_cover) {
          const double z = HeightAbove(a, b, c, c_G.x(), c_G.y());
          if (z > height_above) height_above = z, normal_above = FaceNormal(a, b, c);
        }
        const TriangleClosest q = ClosestPointOnTriangle(c_G, a, b, c);
        const double d2 = (c_G - q.point).squaredNorm();
        if (!(d2 < r2)) continue;
        const Candidate next{q.point, a, b, c, FaceNormal(a, b, c), std::sqrt(d2), q.feature};
        if (num == kMaxCandidates && !(next.distance_m < cand[num - 1].distance_m)) continue;
        int slot = num < kMaxCandidates ? num++ : kMaxCandidates - 1;  // nearest first
        while (slot > 0 && cand[slot - 1].distance_m > next.distance_m) {
          cand[slot] = cand[slot - 1];
          --slot;
        }
        cand[slot] = next;
      }
    }
  }
  if (c_G.z() < height_above) {  // the centre is under the surface: push it out, never through
    if (num == 0) {
      const Vec3 n = normal_above.z() > 0.0 ? normal_above : Vec3::UnitZ();
      out[0] = {n, r + (height_above - c_G.z()) * n.z()};
      return 1;
    }
    const Candidate& q = cand[0];
    out[0] = {TouchNormal(q.point - c_G, q.distance_m, q.face_normal), r + q.distance_m};
    return 1;
  }
  // Above the surface: one touch per local minimum of the distance. A triangle's closest point is
  // one exactly when no nearer triangle contains it (each triangle is convex, so a nearer one
  // through that point lowers the distance right next to it); the same point found on two
  // triangles (their shared edge) counts once.
  int found = 0;
  std::array<int, kMaxContactsPerSphere> taken{};
  for (int t = 0; t < num && found < kMaxContactsPerSphere; ++t) {
    const Candidate& q = cand[t];
    bool local_min = true;
    for (int k = 0; k < found && local_min; ++k)
      local_min = (cand[taken[k]].point - q.point).squaredNorm() > kSamePoint_m * kSamePoint_m;
    for (int s = 0; s < t && local_min; ++s) {
      const Candidate& o = cand[s];
      if (!(o.distance_m < q.distance_m - 1e-12)) continue;
      const Vec3 on = ClosestPointOnTriangle(q.point, o.a, o.b, o.c).point;
      local_min = (on - q.point).squaredNorm() > kSamePoint_m * kSamePoint_m;
    }
    if (!local_min) continue;
    Vec3 n;
    if (q.feature == TriangleFeature::kFace && q.face_normal.squaredNorm() > 0.5) {
      n = q.face_normal.dot(c_G - q.point) >= 0.0 ? q.face_normal : Vec3(-q.face_normal);
    } else {
      n = TouchNormal(c_G - q.point, q.distance_m, q.face_normal);
    }
    // A touch whose normal is within 30 degrees (kPatchCos) of a deeper one's belongs to its
    // patch (a gently folded surface: one contact, as PhysX reduces a patch).
    bool own_patch = true;
    for (int k = 0; k < found && own_patch; ++k) own_patch = out[k].normal_G.dot(n) < kPatchCos;
    if (!own_patch) continue;
    out[found] = {n, r - q.distance_m};
    taken[found++] = t;
  }
  // Most upward normal first (tread before riser): a sphere's k-th touch keeps its meaning from
  // step to step when two depths swap, so the contact operator cached for it (physics_step.cc)
  // stays the one of the same face.
  for (int k = 1; k < found; ++k)
    for (int j = k; j > 0 && out[j].normal_G.z() > out[j - 1].normal_G.z(); --j)
      std::swap(out[j], out[j - 1]);
  return found;
}

double MaxContactRadius(const RobotModel& model) {
  double r = 0.0;
  for (const ContactPoint& cp : model.contact_points) r = std::max(r, cp.radius_m);
  return r;
}

}  // namespace mtac::sim
