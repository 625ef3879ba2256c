#pragma once
// The coupled, linearly implicit contact solve (simbody_lessons section 7, docs/simulation.md).
//
// For the m touching points with unit terrain normals n_i, penetrations pen_i and contact-free
// end-of-step velocities v_free = J (u + dt udot_free), find the contact forces F (3m, world
// frame) that satisfy, with the end-of-step velocity v = v_free + dt A F (A = J M^-1 J^T):
//   F_i = k pen_i n_i - C_i v_i,   C_i = c n_i n_i^T + D_i (I - n_i n_i^T),
// i.e. (I + dt C A) F = K pen - C v_free: spring explicit, damping and friction implicit. Friction
// is regularised Coulomb, F_t = -mu F_n v_t / max(|v_t|, v_eps), solved as a slope D_i on the
// end-of-step slip velocity: sticking points D_i = mu F_n,i / v_eps (creep below v_eps), slipping
// points the secant D_i = mu F_n,i / |v_t,i| refreshed from the new slip speed, so friction always
// opposes the slip and adds no energy. After each solve, points that pull (F_n < 0) leave, sticking
// points outside the cone slip, slopes are refreshed, and the system is solved again; finally
// |F_t| <= mu F_n is enforced.

#include "sim/robot_data.h"
#include "sim/sim_params.h"

namespace mtac::sim {

using ContactVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContactRows, 1>;

struct ContactProblem {
  int num_points = 0;
  ContactMatrix A;                               // (3m x 3m) Delassus operator, G frame
  ContactVector v_free;                          // (3m) m/s
  std::array<Vec3, kMaxContactPoints> normal_G;  // unit normals
  std::array<double, kMaxContactPoints> penetration_m;
};

// Solves for F (3m, N, world frame) and returns the number of linear solves (rounds) it took.
// No heap allocation.
int SolveImplicitContact(const ContactProblem& problem, const ContactConfig& contact,
                         double friction, double dt_s, ContactVector& F);

// The explicit law with the same constants: F_i = k pen_i n_i - C_i v_i at the given velocities
// (problem.v_free holds the step-start velocities; A is not used), then the Coulomb cap.
void CalcExplicitContact(const ContactProblem& problem, const ContactConfig& contact,
                         double friction, ContactVector& F);

}  // namespace mtac::sim
