#pragma once
// The terrain as the contact spheres feel it (config `contact.terrain_surface`, docs/simulation.md,
// "Terrain surface"):
//  - "trimesh" (default): the previous work's slope-corrected triangle mesh
//    (terrain/collision_mesh.h), whose stair risers and block sides are vertical walls, touched
//    by the closest point. A sphere whose centre is above the surface touches it at every local
//    minimum of the distance closer than its radius (a tread gives one contact with the face
//    normal, an edge one with the rounded normal from the edge to the centre, an inner corner one
//    on each face): penetration = radius - distance, normal from the surface point to the centre.
//    Touches whose normals lie within 30 degrees of a deeper one's are that one's patch and add
//    no contact (a foot in a shallow fold of bumpy ground: one contact; tread and riser: two).
//    A centre below the surface is pushed out, never through: one contact toward the nearest
//    surface point within its radius (normal from the centre to that point, penetration = radius
//    + distance), or straight up along the normal of the face above it when no surface point is
//    that close. Outside the mesh's interior (the outermost ring of cells) the bilinear rule holds.
//  - "bilinear": the bilinear heightfield under the sphere's centre, normal from its gradient and
//    penetration measured along it from the centre's vertical offset (the ablation; mtac's
//    surface before the trimesh).
// Built once per batch from the heightfield (which must outlive it) and then only read, from any
// number of threads; a query allocates nothing.

#include <array>

#include "sim/robot_model.h"
#include "terrain/collision_mesh.h"
#include "terrain/heightfield.h"

namespace mtac::sim {

// One touch of a sphere: unit normal from the terrain into the sphere, and the penetration.
struct SurfaceContact {
  Vec3 normal_G = Vec3::UnitZ();
  double penetration_m = 0.0;
};
using SphereContacts = std::array<SurfaceContact, kMaxContactsPerSphere>;

// One touch of a capsule (TouchCapsule): the sphere of the capsule that touches (its centre on
// the segment), which part of the capsule it belongs to, and the touch.
struct CapsuleTouch {
  enum Part { kEndA = 0, kEndB = 1, kInterior = 2 };
  SurfaceContact contact;
  Vec3 centre_G = Vec3::Zero();
  int part = kEndA;
};
// Each part touches at most kMaxContactsPerSphere times.
using CapsuleContacts = std::array<CapsuleTouch, 3 * kMaxContactsPerSphere>;

class TerrainSurface {
 public:
  // `max_radius_m`: the largest sphere that will be queried.
  TerrainSurface(const terrain::Heightfield& field, const ContactConfig& contact,
                 double max_radius_m);

  // Touches of the sphere (centre c_G, radius) with the surface, the most upward normal first;
  // returns how many (0 to kMaxContactsPerSphere) were written to `out`.
  int Touch(const Vec3& c_G, double radius_m, SphereContacts& out) const;

  // Touches of the capsule of segment [a_G, b_G] and radius `radius_m` with the trimesh surface
  // (docs/simulation.md, "Capsules"): the touches of its two end spheres, then the interior
  // ones, where the distance from the segment's interior to the mesh has a local minimum (a riser
  // nose or a ridge under the shank; the first or last point of a line contact), each as the
  // deepest touch of the sphere centred there, ordered along the segment. An interior touch in
  // the patch of one found before (normal within 30 degrees, surface point within one radius)
  // adds no contact. The interior of a flat contact adds none: the ends carry it. Returns the
  // number written to `out`, parts in order kEndA, kEndB, kInterior. Allocates nothing.
  int TouchCapsule(const Vec3& a_G, const Vec3& b_G, double radius_m, CapsuleContacts& out) const;

  bool is_trimesh() const { return trimesh_; }
  const terrain::Heightfield& field() const { return *field_; }
  const terrain::CollisionMesh& mesh() const { return mesh_; }

 private:
  int TouchBilinear(const Vec3& c_G, double radius_m, SphereContacts& out) const;
  int TouchMesh(const Vec3& c_G, double radius_m, SphereContacts& out) const;
  // The deepest touch of the sphere at c_G; penetration 0 when it touches nothing.
  SurfaceContact DeepestTouch(const Vec3& c_G, double radius_m) const;

  const terrain::Heightfield* field_;
  bool trimesh_;
  terrain::CollisionMesh mesh_;  // empty for "bilinear"
};

// The largest contact sphere radius of a model.
double MaxContactRadius(const RobotModel& model);

}  // namespace mtac::sim
