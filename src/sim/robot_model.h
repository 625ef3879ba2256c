#pragma once
// The constant robot model shared by every simulated robot: the merged-body description, the
// simulator configuration, the DOF order, the foot spheres and the contact points. Built once
// (BuildRobotModel) and then only read, from any number of threads.
//
// Generalized coordinates follow Simbody's layout for this tree (checked when a System is built):
// q = [quaternion of X_GB (w, x, y, z), p_GB_G, joint angles in body order],
// u = [w_GB_G, v_GB_G, joint rates in body order]. "DOF order" is config.joint_names order.

#include <memory>
#include <string>
#include <vector>

#include "sim/actuator_network.h"
#include "sim/robot_description.h"
#include "sim/sim_params.h"

namespace mtac::sim {

// A shape that can touch the terrain (contact.method.capsules):
//  - kSphere: a foot sphere, a sphere of the URDF, or one sample sphere of a capsule
//    ("sampled_spheres");
//  - a capsule ("segment") is three consecutive points: its two end spheres (kCapsuleEnd, whose
//    touches the third point finds) and its segment (kCapsuleSegment, p_BC_B to p_BD_B), which
//    TerrainSurface::TouchCapsule collides whole. Each point has kMaxContactsPerSphere slots.
struct ContactPoint {
  enum class Kind { kSphere, kCapsuleEnd, kCapsuleSegment };
  int body = 0;                // merged body index
  Vec3 p_BC_B = Vec3::Zero();  // sphere centre (kCapsuleSegment: the first cap centre), m
  double radius_m = 0.0;
  int foot = -1;  // index into RobotModel::feet, -1 when not a foot
  Kind kind = Kind::kSphere;
  Vec3 p_BD_B = Vec3::Zero();  // kCapsuleSegment: the second cap centre, m
  int shape = -1;              // index into RobotDescription::shapes
};

// A sphere touches the terrain at up to this many points at once (an inner stair corner: the tread
// and the riser; a block's inner corner: the tread and two sides). Contact slot
// `point * kMaxContactsPerSphere + k` is the k-th touch of contact point `point`.
inline constexpr int kMaxContactsPerSphere = 3;
inline constexpr int ContactPointOfSlot(int slot) { return slot / kMaxContactsPerSphere; }

struct RobotModel {
  RobotDescription description;
  SimConfig config;
  int num_joints = 0;            // revolute joints (= num_dofs)
  int nq = 0;                    // 7 + num_joints
  int nu = 0;                    // 6 + num_joints
  bool implicit_contact = true;  // config.contact.solver == "implicit"
  // config.contact.method.implicit_solve == "cholesky": SolveImplicitContactCholesky, and M^-1 J^T
  // from a factorised mass matrix (physics_step.cc).
  bool cholesky_solve = true;
  // config.actuator.model == "network": the drive model every joint shares; null for the PD.
  std::shared_ptr<const ActuatorNetwork> actuator_network;
  std::vector<int> dof_joint;                 // DOF d -> joint index (body order)
  std::vector<double> default_joint_pos_rad;  // per joint (body order)
  std::vector<int> feet_point;                // foot f -> index into contact_points
  std::vector<ContactPoint> contact_points;   // feet first, then the other shapes' points
  // For each body, the joint indices from the root down to the body's own joint (root: empty).
  std::vector<std::vector<int>> body_joint_chain;

  int num_dofs() const { return num_joints; }
  int num_feet() const { return static_cast<int>(feet_point.size()); }
  int num_bodies() const { return static_cast<int>(description.bodies.size()); }
  int num_contact_slots() const {
    return static_cast<int>(contact_points.size()) * kMaxContactsPerSphere;
  }
  static constexpr int kQBase = 7;
  static constexpr int kUBase = 6;
};

// Builds the model from a loaded description and a validated config, loading the actuator network
// (config.actuator.network_file, relative paths against `base_dir`) when the config asks for it.
// Throws mtac::Error naming `description.source` when a configured joint or foot link is missing.
RobotModel BuildRobotModel(RobotDescription description, const SimConfig& config,
                           const std::string& base_dir = ".");
// Loads config.urdf (relative paths against `base_dir`) and builds the model.
RobotModel LoadRobotModel(const SimConfig& config, const std::string& base_dir = ".");

// Forward kinematics without Simbody: X_GB of every body for base pose X_GB0 and joint angles in
// body order.
std::vector<Transform> CalcBodyPoses(const RobotModel& model, const Transform& X_GB0,
                                     const std::vector<double>& joint_pos_rad);

}  // namespace mtac::sim
