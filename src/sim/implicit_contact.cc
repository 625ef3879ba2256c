#include "sim/implicit_contact.h"

#include <cmath>

#include <Eigen/LU>

namespace mtac::sim {
namespace {

// Tangential part of v with respect to unit normal n.
Vec3 Tangential(const Vec3& v, const Vec3& n) { return v - n.dot(v) * n; }

}  // namespace

int SolveImplicitContact(const ContactProblem& p, const ContactConfig& contact, double friction,
                         double dt_s, ContactVector& F) {
  const int m = p.num_points;
  const double k = contact.stiffness_N_per_m, c = contact.damping_Ns_per_m;
  const double v_eps = contact.friction_smoothing_mps;
  F.setZero(3 * m);
  enum class Mode { kOff, kStick, kSlip };
  std::array<Mode, kMaxContactPoints> mode{};
  std::array<double, kMaxContactPoints> slope{};  // stick friction slope D_i = mu F_n / v_eps
  for (int i = 0; i < m; ++i) {
    mode[i] = Mode::kStick;
    const double fn = k * p.penetration_m[i] - c * p.normal_G[i].dot(p.v_free.segment<3>(3 * i));
    slope[i] = friction * std::max(0.0, fn) / v_eps;
  }
  ContactMatrix system(3 * m, 3 * m);
  ContactVector rhs(3 * m), v_new(3 * m);
  Eigen::PartialPivLU<ContactMatrix> lu(3 * m);
  const int max_rounds = contact.friction_passes + 2 * m;
  int num_solves = 0;
  for (int round = 0; round < max_rounds; ++round) {
    // 1. Assemble: normal rows n n^T (F_i + dt c (A F)_i) = n (k pen - c n.v_free); stick rows
    //    P_t (F_i + dt D (A F)_i) = -P_t D v_free, with D = mu F_n / v_eps when sticking and the
    //    secant slope D = mu F_n / |v_t| when slipping (first 0, then from the new slip speed), so
    //    friction always opposes the end-of-step slip and never adds energy. (A slip force of fixed
    //    direction and magnitude made thrashing legs diverge at 5 ms.)
    for (int i = 0; i < m; ++i) {
      const Vec3& n = p.normal_G[i];
      const Mat3 Pn = n * n.transpose(), Pt = Mat3::Identity() - Pn;
      auto rows = system.middleRows<3>(3 * i);
      const Vec3 v = p.v_free.segment<3>(3 * i);
      if (mode[i] == Mode::kOff) {
        rows.setZero();
        rows.block<3, 3>(0, 3 * i).setIdentity();
        rhs.segment<3>(3 * i).setZero();
        continue;
      }
      const Mat3 C = c * Pn + slope[i] * Pt;  // stick: mu F_n / v_eps; slip: mu F_n / |v_t|
      rows.noalias() = dt_s * C * p.A.middleRows<3>(3 * i);
      rhs.segment<3>(3 * i) = k * p.penetration_m[i] * n - C * v;
      rows.block<3, 3>(0, 3 * i) += Mat3::Identity();
    }
    // 2. Solve and compute the implied end-of-step velocities.
    lu.compute(system);
    F = lu.solve(rhs);
    ++num_solves;
    v_new.noalias() = p.v_free + dt_s * p.A * F;
    // 3. Update: pulling points leave (most negative first), sticking points whose force exceeds
    //    the friction cone slip, slopes follow the new normal forces and slip speeds.
    bool changed = false;
    int worst = -1;
    double worst_fn = 0.0;
    for (int i = 0; i < m; ++i) {
      if (mode[i] == Mode::kOff) continue;
      const Vec3& n = p.normal_G[i];
      const Vec3 f = F.segment<3>(3 * i);
      const double fn = n.dot(f);
      if (fn < worst_fn) worst = i, worst_fn = fn;
      const Vec3 ft = Tangential(f, n), vt = Tangential(v_new.segment<3>(3 * i), n);
      if (mode[i] == Mode::kStick && ft.norm() > friction * std::max(fn, 0.0) * (1.0 + 1e-9)) {
        mode[i] = Mode::kSlip;  // outside the cone: solve frictionless once for the slip speed
        slope[i] = 0.0;
        changed = true;
        continue;
      }
      const double target = mode[i] == Mode::kStick
                                ? friction * std::max(0.0, fn) / v_eps
                                : friction * std::max(0.0, fn) / std::max(vt.norm(), v_eps);
      if (std::abs(target - slope[i]) > 1e-3 * (slope[i] + 1.0)) {
        slope[i] = target;
        changed |= mode[i] == Mode::kSlip || round < contact.friction_passes;
      }
    }
    if (worst >= 0) {
      mode[worst] = Mode::kOff;
      changed = true;
    }
    if (!changed) break;
  }
  // 4. Coulomb cap (guards the last iterate).
  for (int i = 0; i < m; ++i) {
    const Vec3& n = p.normal_G[i];
    const Vec3 f = F.segment<3>(3 * i);
    const double fn = std::max(0.0, n.dot(f));
    Vec3 ft = Tangential(f, n);
    const double cap = friction * fn;
    if (ft.norm() > cap) ft *= cap / ft.norm();
    F.segment<3>(3 * i) = fn * n + ft;
  }
  return num_solves;
}

void CalcExplicitContact(const ContactProblem& p, const ContactConfig& contact, double friction,
                         ContactVector& F) {
  const double v_eps = contact.friction_smoothing_mps;
  F.setZero(3 * p.num_points);
  for (int i = 0; i < p.num_points; ++i) {
    const Vec3& n = p.normal_G[i];
    const Vec3 v = p.v_free.segment<3>(3 * i);
    const double fn = std::max(
        0.0, contact.stiffness_N_per_m * p.penetration_m[i] - contact.damping_Ns_per_m * n.dot(v));
    const Vec3 vt = Tangential(v, n);
    F.segment<3>(3 * i) = fn * n - friction * fn / std::max(vt.norm(), v_eps) * vt;
  }
}

}  // namespace mtac::sim
