#pragma once
// Closest point of a triangle to a point (Ericson, Real-Time Collision Detection, 5.1.5), with the
// feature it lies on. A degenerate triangle (zero area: collinear or repeated vertices, as the
// slope-corrected terrain mesh makes at some corners) is treated as its three edges.

#include "sim/robot_description.h"

namespace mtac::sim {

enum class TriangleFeature { kFace, kEdge, kVertex };

struct TriangleClosest {
  Vec3 point = Vec3::Zero();
  TriangleFeature feature = TriangleFeature::kFace;
};

// Closest point of triangle (a, b, c) to p.
TriangleClosest ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Closest point of segment [a, b] to p (a when a == b).
Vec3 ClosestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace mtac::sim
