#pragma once
// A robot as mtac's simulator sees it: a tree of rigid bodies (fixed-joint chains of the URDF
// already merged), one free-floating root and revolute joints, plus collision shapes. Built once
// from a URDF (urdf_loader.h) and never changed. SI units, radians; all poses are rigid transforms
// X_AB (frame B measured and expressed in frame A).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mtac::sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Transform = Eigen::Isometry3d;

// Mass, centre of mass and rotational inertia of one rigid body, in the body's own frame.
struct MassProperties {
  double mass_kg = 0.0;
  Vec3 p_BCm_B = Vec3::Zero();  // centre of mass from the body origin, m
  Mat3 I_Bcm_B = Mat3::Zero();  // inertia about the centre of mass, kg m^2
};

// Combines two sets of mass properties expressed in the same frame (parallel-axis theorem).
MassProperties CombineMass(const MassProperties& a, const MassProperties& b);
// The mass properties of a body part given in frame C, re-expressed in frame B (X_BC).
MassProperties TransformMass(const MassProperties& m_C, const Transform& X_BC);

// A collision shape. Capsules have their axis along the shape frame's z (URDF cylinders become
// capsules, as in legged_gym); `length_m` is the distance between the two cap centres.
struct CollisionShape {
  enum class Kind { kSphere, kCapsule };
  Kind kind = Kind::kSphere;
  double radius_m = 0.0;
  double length_m = 0.0;
  Transform X_BS = Transform::Identity();  // shape frame in its (merged) body frame
  std::string link_name;                   // the URDF link that declared it
  int body = 0;                            // index into RobotDescription::bodies
};

// One merged rigid body. Its frame is the frame of the first URDF link of its fixed chain.
struct BodyDescription {
  std::string name;                       // the head link's name (e.g. "LF_SHANK")
  std::vector<std::string> merged_links;  // every URDF link merged into it, head first
  std::vector<Transform> X_BL;            // each merged link's frame in the body frame
  MassProperties mass;
  int parent = -1;  // -1 for the root (free-floating base)
  int joint = -1;   // index into RobotDescription::joints; -1 for the root
};

// A revolute joint between a parent body and a child body.
struct JointDescription {
  std::string name;
  int parent_body = 0;
  int child_body = 0;
  Transform X_PJ = Transform::Identity();  // joint frame in the parent body frame
  Vec3 axis_J = Vec3::UnitX();             // unit rotation axis in the joint (= child) frame
  double effort_limit_Nm = 0.0;            // from the URDF <limit>; 0 when absent
  double velocity_limit_rad_per_s = 0.0;
};

struct RobotDescription {
  std::string name;
  std::string source;                    // the URDF path, for messages
  std::vector<BodyDescription> bodies;   // parents before children; bodies[0] is the root
  std::vector<JointDescription> joints;  // one per non-root body, in body order
  std::vector<CollisionShape> shapes;

  double TotalMass() const;
  int FindJoint(const std::string& name) const;  // -1 when absent
  // The body a URDF link was merged into; -1 when no such link.
  int BodyOfLink(const std::string& link_name) const;
};

}  // namespace mtac::sim
