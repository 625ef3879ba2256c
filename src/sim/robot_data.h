#pragma once
// Per-robot mutable data (the "data" half of the model/data split): generalized coordinates, the
// current PD targets, randomised parameters, the cached contact operator and the contact outputs.
// Sized once by MakeRobotData; the step loop only writes into it.

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sim/robot_model.h"

namespace mtac::sim {

// Largest number of simultaneously touching contact points solved together; deeper ones first.
inline constexpr int kMaxContactPoints = 16;
inline constexpr int kMaxContactRows = 3 * kMaxContactPoints;
// Largest nu (6 + revolute joints) of a robot.
inline constexpr int kMaxCoordinates = 48;
using ContactMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxContactRows>;

struct RobotData {
  std::vector<double> q;                     // (nq) see RobotModel for the layout
  std::vector<double> u;                     // (nu)
  std::vector<double> q_initial, u_initial;  // what Reset restores
  std::vector<double> joint_target_rad;      // (num_joints, body order) PD targets q*
  // With the actuator network: each joint's LSTM state (num_joints x kStateSize, body order),
  // zero at an episode's start; empty with the PD.
  std::vector<double> actuator_state;
  double friction = 1.0;            // Coulomb coefficient against the terrain
  double added_base_mass_kg = 0.0;  // quantised; selects the Simbody instance
  double time_s = 0.0;
  long num_steps = 0;

  // Contact operator A = J M^-1 J^T (G frame) of the points in `cached_points`, refreshed every
  // contact.delassus_refresh_steps steps and whenever a point starts touching.
  ContactMatrix delassus;
  // M^-1 J^T of the cached points (nu x 3 cached), applied with the solved forces.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxContactRows>
      minv_jt;
  std::array<int, kMaxContactPoints> cached_points{};  // contact slots (robot_model.h)
  int num_cached_points = 0;
  int delassus_age = 1 << 30;
  std::vector<char> was_touching;  // (num contact slots) touching at the previous step

  // Outputs of the last physics step (world frame G):
  std::vector<double> joint_torque_Nm;     // (num_joints, body order) applied drive torques
  std::vector<Vec3> body_contact_force_G;  // (num_bodies) from non-foot contact points, N
  std::vector<Vec3> foot_contact_force_G;  // (num_feet) N
  std::vector<Vec3> p_GF_G;                // (num_feet) foot sphere centres at the step start, m
  int num_touching_points = 0;
};

RobotData MakeRobotData(const RobotModel& model);

// Accessors of the base state and joint state (DOF order is config.joint_names order).
inline Vec3 p_GB_G(const RobotData& d) { return Vec3(d.q[4], d.q[5], d.q[6]); }
inline Eigen::Quaterniond q_GB(const RobotData& d) {
  return Eigen::Quaterniond(d.q[0], d.q[1], d.q[2], d.q[3]);
}
inline Vec3 w_GB_G(const RobotData& d) { return Vec3(d.u[0], d.u[1], d.u[2]); }
inline Vec3 v_GB_G(const RobotData& d) { return Vec3(d.u[3], d.u[4], d.u[5]); }
// The base's twist expressed in the base frame B: v_GB_B = R_GB^T v_GB_G, w_GB_B = R_GB^T w_GB_G
// (the velocities the observations, rewards and evaluation measure).
struct BaseTwist {
  Vec3 v_GB_B;  // m/s
  Vec3 w_GB_B;  // rad/s
  std::pair<Vec3, Vec3> pair() const { return {v_GB_B, w_GB_B}; }
};
// R_GB: the base orientation's rotation matrix, when the caller has it already.
inline BaseTwist BaseTwistInBase(const RobotData& d, const Eigen::Matrix3d& R_GB) {
  return {R_GB.transpose() * v_GB_G(d), R_GB.transpose() * w_GB_G(d)};
}
inline BaseTwist BaseTwistInBase(const RobotData& d) {
  return BaseTwistInBase(d, q_GB(d).normalized().toRotationMatrix());
}
inline double JointPos(const RobotModel& m, const RobotData& d, int dof) {
  return d.q[RobotModel::kQBase + m.dof_joint[dof]];
}
inline double JointVel(const RobotModel& m, const RobotData& d, int dof) {
  return d.u[RobotModel::kUBase + m.dof_joint[dof]];
}

// Sets the PD targets from an action in DOF order: q* = q_default + action_scale * a.
void SetAction(const RobotModel& model, const double* action, RobotData& data);

// A full initial state. Joint values in DOF order.
struct InitialState {
  Vec3 p_GB_G = Vec3(0, 0, 0.6);
  Eigen::Quaterniond q_GB = Eigen::Quaterniond::Identity();
  Vec3 v_GB_G = Vec3::Zero();
  Vec3 w_GB_G = Vec3::Zero();
  std::vector<double> joint_pos_rad;        // empty = default pose
  std::vector<double> joint_vel_rad_per_s;  // empty = zero
};

// Makes `s` the state Reset restores and applies it (targets = the joint positions' default pose,
// contact cache and outputs cleared, time 0). Throws mtac::Error on wrong vector sizes.
void SetInitialState(const RobotModel& model, const InitialState& s, RobotData& data);
// Restores the state given to SetInitialState exactly.
void ResetRobot(const RobotModel& model, RobotData& data);

}  // namespace mtac::sim
