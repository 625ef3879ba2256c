#include "sim/implicit_contact.h"

#include <cmath>

#include <Eigen/LU>

namespace mtac::sim {
namespace {

// Tangential part of v with respect to unit normal n.
Vec3 Tangential(const Vec3& v, const Vec3& n) { return v - n.dot(v) * n; }

}  // namespace

void SolveImplicitContact(const ContactProblem& p, const ContactConfig& contact, double friction,
                          double dt_s, ContactVector& F) {
  const int m = p.num_points;
  const double k = contact.stiffness_N_per_m, c = contact.damping_Ns_per_m;
  const double v_eps = contact.friction_smoothing_mps;
  F.setZero(3 * m);
  enum class Mode { kOff, kStick, kSlip };
  std::array<Mode, kMaxContactPoints> mode{};
  std::array<double, kMaxContactPoints> slope{};   // stick friction slope D_i = mu F_n / v_eps
  std::array<Vec3, kMaxContactPoints> slip_dir{};  // unit direction of a slipping point's F_t
  for (int i = 0; i < m; ++i) {
    mode[i] = Mode::kStick;
    const double fn = k * p.penetration_m[i] - c * p.normal_G[i].dot(p.v_free.segment<3>(3 * i));
    slope[i] = friction * std::max(0.0, fn) / v_eps;
  }
  ContactMatrix system(3 * m, 3 * m);
  ContactVector rhs(3 * m), v_new(3 * m);
  Eigen::PartialPivLU<ContactMatrix> lu(3 * m);
  const int max_rounds = contact.friction_passes + 2 * m;
  for (int round = 0; round < max_rounds; ++round) {
    // 1. Assemble: normal rows n n^T (F_i + dt c (A F)_i) = n (k pen - c n.v_free); stick rows
    //    P_t (F_i + dt D (A F)_i) = -P_t D v_free; slip rows P_t F_i - mu t (n.F_i) = 0 with t
    //    the unit direction of the friction force.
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
      const Mat3 C = mode[i] == Mode::kStick ? Mat3(c * Pn + slope[i] * Pt) : Mat3(c * Pn);
      rows.noalias() = dt_s * C * p.A.middleRows<3>(3 * i);
      rhs.segment<3>(3 * i) = k * p.penetration_m[i] * n - C * v;
      if (mode[i] == Mode::kStick) {
        rows.block<3, 3>(0, 3 * i) += Mat3::Identity();
      } else {
        rows.block<3, 3>(0, 3 * i) += Pn + Pt - friction * slip_dir[i] * n.transpose();
      }
    }
    // 2. Solve and compute the implied end-of-step velocities.
    lu.compute(system);
    F = lu.solve(rhs);
    v_new.noalias() = p.v_free + dt_s * p.A * F;
    // 3. Update modes: pulling points leave (most negative first), sticking points whose force
    //    exceeds the friction cone slip along their force, slipping points that would reverse
    //    stick again; stick slopes follow the new normal forces.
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
        mode[i] = Mode::kSlip;
        slip_dir[i] = ft.norm() > 0.0 ? Vec3(ft / ft.norm()) : Vec3::Zero();
        changed = true;
      } else if (mode[i] == Mode::kSlip && vt.dot(slip_dir[i]) > 0.0) {
        mode[i] = Mode::kStick;  // the friction force would drive the slip: it sticks
        changed = true;
      } else if (mode[i] == Mode::kSlip && vt.norm() > v_eps) {
        slip_dir[i] = -vt / vt.norm();  // refine the direction from the slip velocity
      }
      const double new_slope = friction * std::max(0.0, fn) / v_eps;
      if (mode[i] == Mode::kStick && std::abs(new_slope - slope[i]) > 1e-6 * (slope[i] + 1.0)) {
        slope[i] = new_slope;
        changed |= round < contact.friction_passes;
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
