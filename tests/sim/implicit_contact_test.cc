// The Cholesky form of the implicit contact solve (SolveImplicitContactCholesky) against the
// reference LU solve (SolveImplicitContact): the same forces in the same rounds, the cone, a
// hand-solved case and the fallbacks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "sim/implicit_contact.h"

namespace mtac::sim {
namespace {

constexpr double kDt = 0.005;
constexpr int kNu = 18;

// A physically shaped problem: A = J M^-1 J^T with M = Q diag(lambda) Q^T (lambda log-uniform in
// [0.05, 50]) and J a point Jacobian (base translation, base rotation about a lever arm of up to
// 0.5 m, three joints of the point's leg), normals mostly up, penetrations 0..5 mm, v_free in
// +-0.5 m/s.
ContactProblem RandomProblem(std::mt19937& rng, int m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Eigen::MatrixXd X(kNu, kNu);
  for (int r = 0; r < kNu; ++r)
    for (int s = 0; s < kNu; ++s) X(r, s) = u(rng);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(X).householderQ();
  Eigen::VectorXd inv_lambda(kNu);
  for (int r = 0; r < kNu; ++r) inv_lambda(r) = 1.0 / (0.05 * std::pow(1000.0, u01(rng)));
  const Eigen::MatrixXd M_inv = Q * inv_lambda.asDiagonal() * Q.transpose();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3 * m, kNu);
  for (int i = 0; i < m; ++i) {
    const Vec3 r(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
    Mat3 skew;
    skew << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    J.block<3, 3>(3 * i, 0).setIdentity();
    J.block<3, 3>(3 * i, 3) = -skew;
    const int leg = i % 4;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) J(3 * i + a, 6 + 3 * leg + b) = 0.5 * u(rng);
  }
  ContactProblem p;
  p.num_points = m;
  p.A = J * M_inv * J.transpose();
  p.v_free.resize(3 * m);
  for (int i = 0; i < m; ++i) {
    const Vec3 n = u01(rng) < 0.85 ? Vec3(0.3 * u(rng), 0.3 * u(rng), 1.0)
                                   : Vec3(u(rng), u(rng), u(rng) + 0.2);
    p.normal_G[i] = n.normalized();
    p.penetration_m[i] = 5e-3 * u01(rng);
    for (int a = 0; a < 3; ++a) p.v_free(3 * i + a) = 0.5 * u(rng);
  }
  return p;
}

double MaxAbsDiff(const ContactVector& a, const ContactVector& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

double MaxAbs(const ContactVector& a) { return a.cwiseAbs().maxCoeff(); }

// F_n >= 0 and |F_t| <= mu F_n at every point.
bool InCone(const ContactProblem& p, const ContactVector& F, double mu) {
  for (int i = 0; i < p.num_points; ++i) {
    const Vec3& n = p.normal_G[i];
    const Vec3 f = F.segment<3>(3 * i);
    const double fn = n.dot(f);
    if (fn < 0.0 || (f - fn * n).norm() > mu * fn * (1.0 + 1e-9)) return false;
  }
  return true;
}

TEST_CASE("Cholesky contact solve: cold start gives the LU forces in the same rounds", "[sim]") {
  const ContactConfig contact;  // k 1.5e5, c 1.5e3, v_eps 1 mm/s, mu 1, 3 friction passes
  std::mt19937 rng(20240611);
  double worst_relative = 0.0;
  long rounds_lu = 0, rounds_cholesky = 0, same_rounds = 0, problems = 0;
  for (double mu : {contact.friction, 0.5}) {
    for (int m = 1; m <= kMaxContactPoints; ++m) {
      for (int trial = 0; trial < 40; ++trial) {
        const ContactProblem p = RandomProblem(rng, m);
        ContactVector F_lu, F;
        const int n_lu = SolveImplicitContact(p, contact, mu, kDt, F_lu);
        const int n = SolveImplicitContactCholesky(p, contact, mu, kDt, F);
        const double relative = MaxAbsDiff(F, F_lu) / (1.0 + MaxAbs(F_lu));
        worst_relative = std::max(worst_relative, relative);
        INFO("m " << m << " trial " << trial << " mu " << mu);
        CHECK(relative <= 1e-6);
        CHECK(InCone(p, F, mu));
        rounds_lu += n_lu;
        rounds_cholesky += n;
        same_rounds += n == n_lu;
        ++problems;
      }
    }
  }
  WARN("cold start, " << problems << " problems: max |dF| / (1 + max |F|) " << worst_relative
                      << "; mean rounds LU " << double(rounds_lu) / problems << ", Cholesky "
                      << double(rounds_cholesky) / problems << " (equal in " << same_rounds << ")");
  CHECK(same_rounds >= problems * 99 / 100);  // a decision on a threshold may flip by rounding
}

TEST_CASE("Cholesky contact solve: one sticking point under A = a I, solved by hand", "[sim]") {
  const ContactConfig contact;
  const double k = contact.stiffness_N_per_m, c = contact.damping_Ns_per_m;
  const double v_eps = contact.friction_smoothing_mps, mu = contact.friction, a = 0.1;
  ContactProblem p;
  p.num_points = 1;
  p.A = ContactMatrix::Identity(3, 3) * a;
  p.normal_G[0] = Vec3::UnitZ();
  p.penetration_m[0] = 2e-3;
  p.v_free = Vec3(0.05, -0.02, -0.1);
  // The normal row decouples: F_z = (k pen - c v_z) / (1 + dt c a) = 450 / 1.75. The first round
  // uses the stick slope of the free estimate, the second mu F_z / v_eps, which the third keeps:
  // F_t = -D v_t / (1 + dt D a), inside the cone since |v_t| < v_eps + dt a mu F_z.
  const double fz = (k * 2e-3 + c * 0.1) / (1.0 + kDt * c * a);
  const double D = mu * fz / v_eps;
  const Vec3 expected(-D * 0.05 / (1.0 + kDt * D * a), D * 0.02 / (1.0 + kDt * D * a), fz);
  CHECK(fz == Approx(257.142857142857).epsilon(1e-12));
  ContactVector F;
  CHECK(SolveImplicitContactCholesky(p, contact, mu, kDt, F) == 2);
  CHECK(F.size() == 3);
  for (int r = 0; r < 3; ++r) CHECK(F(r) == Approx(expected(r)).epsilon(1e-12));
  ContactVector F_lu;
  CHECK(SolveImplicitContact(p, contact, mu, kDt, F_lu) == 2);
  CHECK(MaxAbsDiff(F, F_lu) <= 1e-12 * fz);
}

TEST_CASE("Cholesky contact solve falls back to LU without damping or a factorisation", "[sim]") {
  std::mt19937 rng(3);
  ContactConfig contact;
  const double mu = contact.friction;
  SECTION("c = 0") {
    contact.damping_Ns_per_m = 0.0;
    for (int m : {1, 4, 12}) {
      ContactProblem p = RandomProblem(rng, m);
      ContactVector F_lu, F;
      const int n_lu = SolveImplicitContact(p, contact, mu, kDt, F_lu);
      CHECK(SolveImplicitContactCholesky(p, contact, mu, kDt, F) == n_lu);
      CHECK(F == F_lu);  // bit for bit: the same function
    }
  }
  SECTION("I + dt S A S not positive definite (an unphysical A)") {
    ContactProblem p = RandomProblem(rng, 3);
    p.A = -p.A - ContactMatrix::Identity(9, 9);
    ContactVector F_lu, F;
    const int n_lu = SolveImplicitContact(p, contact, mu, kDt, F_lu);
    CHECK(SolveImplicitContactCholesky(p, contact, mu, kDt, F) == n_lu + 1);
    CHECK(F == F_lu);
  }
}

}  // namespace
}  // namespace mtac::sim
