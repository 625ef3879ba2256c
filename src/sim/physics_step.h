#pragma once
// One physics step of one robot (docs/simulation.md):
//  1. load q, u into the worker's State and realise Position and Velocity;
//  2. PD torques (every step), gravity, udot_free = M^-1 (f - bias) via Simbody's residual
//     operator and O(n) M^-1;
//  3. touching contact points (each sphere's touches of the terrain surface, terrain_surface.h):
//     station Jacobian J from the body poses, the Delassus operator
//     A = J M^-1 J^T and M^-1 J^T (M^-1 J^T from a factorised mass matrix with the Cholesky method,
//     by Simbody's M^-1 per column with the LU one; cached, refreshed every
//     contact.delassus_refresh_steps steps and at each new contact), the coupled implicit solve
//     (implicit_contact.h), and
//     udot = udot_free + (M^-1 J^T) F;
//  4. semi-implicit Euler: u += dt udot, q += dt N(q) u, base quaternion normalised.

#include <vector>

#include <Simbody.h>
#include <Eigen/Cholesky>

#include "sim/contact_work.h"
#include "sim/implicit_contact.h"
#include "sim/robot_data.h"
#include "sim/simbody_instance.h"
#include "sim/terrain_surface.h"

namespace mtac::sim {

// Per-thread buffers, sized once for a model.
struct StepScratch {
  SimTK::Vector mobility_forces, zero_udot, residual, udot_free, udot, vec_in, vec_out, qdot;
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  std::vector<Transform> X_GB;  // body poses
  std::vector<Vec3> w_GB_G, v_GB_G;
  std::vector<Vec3> joint_axis_G, joint_origin_G;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxCoordinates>
      J;  // (3m x nu)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxContactRows> MinvJT;
  Eigen::VectorXd u_free;  // (nu)
  // contact.method.implicit_solve "cholesky": M^-1 J^T of a Delassus refresh from the mass matrix
  // (nu x nu) and its Cholesky factor, instead of one Simbody M^-1 solve per column.
  using MassMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxCoordinates>;
  MassMatrix M;
  Eigen::LLT<MassMatrix> M_llt;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxCoordinates> Jv, Jw;  // (3 x nu) of a body
  std::array<int, kMaxContactPoints> touching{};    // contact slots (robot_model.h)
  std::array<Vec3, kMaxContactPoints> station_B{};  // contact points on bodies
  ContactProblem problem;
  ContactVector F;
  // When not null, the seconds spent finding the touching points (terrain queries) are added
  // here (the owning worker's slot; core/phase_profile.h).
  double* contact_geometry_s = nullptr;
  ContactWork work;  // what this worker's steps did (counted always; read by the benchmarks)
};

StepScratch MakeStepScratch(const RobotModel& model);

// Advances `data` by model.config.dt_s on `surface` using `inst` (whose added mass must match).
void StepRobot(const RobotModel& model, const TerrainSurface& surface, SimbodyInstance& inst,
               StepScratch& scratch, RobotData& data);

}  // namespace mtac::sim
