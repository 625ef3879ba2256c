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
//
// Two solvers of that same law: SolveImplicitContact, the reference ("lu"), assembles the 3m x 3m
// system and refactorises it with a pivoted LU in every round; SolveImplicitContactCholesky
// symmetrises it: with S_i = sqrt(c) n n^T + sqrt(D_i) (I - n n^T) (S S = C),
// F = S (I + dt S A S)^-1 g, g_i = (k pen_i / sqrt(c)) n_i - S_i v_free_i, and I + dt S A S is
// symmetric positive definite, so each round is a Cholesky factorisation of the active points
// only.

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

// The same law and active-set rules as SolveImplicitContact, each round a Cholesky (LLT)
// factorisation of I + dt S A S over the active points only (A symmetrised; solved in each point's
// contact frame, where S_i is diagonal). It takes the reference's rounds and gives its forces up
// to rounding (tests/sim/implicit_contact_test.cc: relative 1e-6 on random and recorded problems).
// Falls back to SolveImplicitContact when damping_Ns_per_m <= 0 or a factorisation fails; the
// returned count then includes the reference's solves. No heap allocation.
int SolveImplicitContactCholesky(const ContactProblem& problem, const ContactConfig& contact,
                                 double friction, double dt_s, ContactVector& F);

// The explicit law with the same constants: F_i = k pen_i n_i - C_i v_i at the given velocities
// (problem.v_free holds the step-start velocities; A is not used), then the Coulomb cap.
void CalcExplicitContact(const ContactProblem& problem, const ContactConfig& contact,
                         double friction, ContactVector& F);

}  // namespace mtac::sim
