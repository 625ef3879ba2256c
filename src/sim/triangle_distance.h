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

// Closest points of segments [p1, q1] and [p2, q2] (Ericson 5.1.9): parameters s, t in [0, 1]
// of c1 = p1 + s (q1 - p1) and c2 = p2 + t (q2 - p2). Parallel segments give one of the closest
// pairs; a segment of zero length acts as its point.
struct SegmentClosest {
  double s = 0.0, t = 0.0;
  Vec3 c1 = Vec3::Zero(), c2 = Vec3::Zero();
};
SegmentClosest ClosestPointsOfSegments(const Vec3& p1, const Vec3& q1, const Vec3& p2,
                                       const Vec3& q2);

}  // namespace mtac::sim
