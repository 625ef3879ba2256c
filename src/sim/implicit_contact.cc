#include "sim/implicit_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace mtac::sim {
namespace {

// Tangential part of v with respect to unit normal n.
Vec3 Tangential(const Vec3& v, const Vec3& n) { return v - n.dot(v) * n; }

// Orthonormal contact frame [t1 t2 n] of the unit normal n: columns are the frame's axes in G.
Mat3 ContactFrame(const Vec3& n) {
  const Vec3 axis = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = Tangential(axis, n).normalized();
  Mat3 R;
  R << t1, n.cross(t1), n;
  return R;
}

// Modes of a point in the active-set loop.
constexpr uint8_t kStick = 0;  // friction slope mu F_n / v_eps, inside the cone
constexpr uint8_t kSlip = 1;   // secant slope mu F_n / max(|v_t|, v_eps)
constexpr uint8_t kOff = 2;    // F_i = 0 (the point would pull)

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

namespace {

// In place, the Cholesky factor L (lower triangle, L L^T = a) of the symmetric positive definite
// n x n matrix whose lower triangle `a` holds; false when a pivot is not positive. Left-looking,
// column by column, so that every inner loop runs down a column (contiguous): for the sizes here
// (n <= 48) this is several times faster than Eigen::LLT's blocked path and its bookkeeping.
bool CholeskyInPlace(ContactMatrix& a, int n) {
  double* col = a.data();
  const Eigen::Index ld = a.outerStride();
  for (int j = 0; j < n; ++j) {
    double* cj = col + j * ld;
    for (int k = 0; k < j; ++k) {
      const double* ck = col + k * ld;
      const double ajk = ck[j];
      for (int i = j; i < n; ++i) cj[i] -= ck[i] * ajk;
    }
    if (!(cj[j] > 0.0)) return false;
    const double d = std::sqrt(cj[j]);
    cj[j] = d;
    const double inv = 1.0 / d;
    for (int i = j + 1; i < n; ++i) cj[i] *= inv;
  }
  return true;
}

// x = (L L^T)^-1 b in place, L from CholeskyInPlace.
void CholeskySolveInPlace(const ContactMatrix& l, int n, ContactVector& x) {
  const double* col = l.data();
  const Eigen::Index ld = l.outerStride();
  for (int j = 0; j < n; ++j) {  // L y = b, column by column
    const double* cj = col + j * ld;
    const double y = x[j] / cj[j];
    x[j] = y;
    for (int i = j + 1; i < n; ++i) x[i] -= cj[i] * y;
  }
  for (int j = n - 1; j >= 0; --j) {  // L^T x = y: row j of L^T is column j of L
    const double* cj = col + j * ld;
    double s = x[j];
    for (int i = j + 1; i < n; ++i) s -= cj[i] * x[i];
    x[j] = s / cj[j];
  }
}

}  // namespace

int SolveImplicitContactCholesky(const ContactProblem& p, const ContactConfig& contact,
                                 double friction, double dt_s, ContactVector& F) {
  const int m = p.num_points;
  const double k = contact.stiffness_N_per_m, c = contact.damping_Ns_per_m;
  const double v_eps = contact.friction_smoothing_mps;
  if (!(c > 0.0)) return SolveImplicitContact(p, contact, friction, dt_s, F);
  const double sqrt_c = std::sqrt(c);
  // Everything below is in the points' contact frames R_i = [t1 t2 n] (x, y tangential, z
  // normal), where S_i = diag(sqrt(D_i), sqrt(D_i), sqrt(c)): a round scales the rotated,
  // symmetrised A instead of multiplying 3x3 blocks.
  std::array<Mat3, kMaxContactPoints> R;
  for (int i = 0; i < m; ++i) R[i] = ContactFrame(p.normal_G[i]);
  ContactMatrix A(3 * m, 3 * m);
  ContactVector v_free(3 * m);
  for (int i = 0; i < m; ++i) {
    v_free.segment<3>(3 * i).noalias() = R[i].transpose() * p.v_free.segment<3>(3 * i);
    for (int j = 0; j <= i; ++j) {
      const Mat3 sym =
          0.5 * (p.A.block<3, 3>(3 * i, 3 * j) + p.A.block<3, 3>(3 * j, 3 * i).transpose());
      const Mat3 block = R[i].transpose() * sym * R[j];
      A.block<3, 3>(3 * i, 3 * j) = block;
      A.block<3, 3>(3 * j, 3 * i) = block.transpose();
    }
  }
  // As the reference: every point starts sticking, with the slope of the free estimate of F_n.
  std::array<uint8_t, kMaxContactPoints> mode{};
  std::array<double, kMaxContactPoints> slope{};
  for (int i = 0; i < m; ++i) {
    mode[i] = kStick;
    slope[i] = friction * std::max(0.0, k * p.penetration_m[i] - c * v_free(3 * i + 2)) / v_eps;
  }
  ContactMatrix system;
  ContactVector rhs, F_local(3 * m), v_new(3 * m), scale(3 * m);
  std::array<int, kMaxContactPoints> active{};
  const int max_rounds = contact.friction_passes + 2 * m;
  int num_solves = 0;
  for (int round = 0; round < max_rounds; ++round) {
    // 1. Assemble the lower triangle of I + dt S A S over the active points and g (S g is the
    //    reference's right-hand side k pen n - C v_free).
    int num_active = 0;
    for (int i = 0; i < m; ++i) {
      if (mode[i] != kOff) active[num_active++] = i;
      scale.segment<2>(3 * i).setConstant(std::sqrt(slope[i]));
      scale(3 * i + 2) = sqrt_c;
    }
    system.resize(3 * num_active, 3 * num_active);
    rhs.resize(3 * num_active);
    for (int b = 0; b < num_active; ++b) {
      const int j = active[b];
      for (int a = b; a < num_active; ++a) {
        const int i = active[a];
        system.block<3, 3>(3 * a, 3 * b) = dt_s * scale.segment<3>(3 * i).asDiagonal() *
                                           A.block<3, 3>(3 * i, 3 * j) *
                                           scale.segment<3>(3 * j).asDiagonal();
      }
      system.block<3, 3>(3 * b, 3 * b) += Mat3::Identity();
      rhs.segment<3>(3 * b) = -scale.segment<3>(3 * j).cwiseProduct(v_free.segment<3>(3 * j));
      rhs(3 * b + 2) += k * p.penetration_m[j] / sqrt_c;
    }
    // 2. Solve, F = S y, and the implied end-of-step velocities.
    ++num_solves;
    if (num_active > 0) {
      if (!CholeskyInPlace(system, 3 * num_active))
        return num_solves + SolveImplicitContact(p, contact, friction, dt_s, F);
      CholeskySolveInPlace(system, 3 * num_active, rhs);
    }
    F_local.setZero();
    for (int a = 0; a < num_active; ++a) {
      const int i = active[a];
      F_local.segment<3>(3 * i) = scale.segment<3>(3 * i).cwiseProduct(rhs.segment<3>(3 * a));
    }
    v_new.noalias() = v_free + dt_s * A * F_local;
    // 3. Update as SolveImplicitContact: pulling points leave (most negative first), sticking
    //    points outside the cone slip, slopes follow the new normal forces and slip speeds.
    bool changed = false;
    int worst = -1;
    double worst_fn = 0.0;
    for (int i = 0; i < m; ++i) {
      if (mode[i] == kOff) continue;
      const double fn = F_local(3 * i + 2);
      if (fn < worst_fn) worst = i, worst_fn = fn;
      const double ft = F_local.segment<2>(3 * i).norm(), vt = v_new.segment<2>(3 * i).norm();
      // Outside the cone: solve frictionless once for the slip speed. A pulling point is always
      // outside (the cone of F_n < 0 is empty); the reference gets there through the rounding
      // noise of its F_t (exactly 0 here when the slope is 0), and the paths must agree.
      if (mode[i] == kStick && (fn < 0.0 || ft > friction * fn * (1.0 + 1e-9))) {
        mode[i] = kSlip;
        slope[i] = 0.0;
        changed = true;
        continue;
      }
      const double target = mode[i] == kStick ? friction * std::max(0.0, fn) / v_eps
                                              : friction * std::max(0.0, fn) / std::max(vt, v_eps);
      if (std::abs(target - slope[i]) > 1e-3 * (slope[i] + 1.0)) {
        slope[i] = target;
        changed |= mode[i] == kSlip || round < contact.friction_passes;
      }
    }
    if (worst >= 0) {
      mode[worst] = kOff;
      changed = true;
    }
    if (!changed) break;
  }
  // 4. Coulomb cap (guards the last iterate), back to the world frame.
  F.resize(3 * m);
  for (int i = 0; i < m; ++i) {
    const double fn = std::max(0.0, F_local(3 * i + 2));
    Eigen::Vector2d ft = F_local.segment<2>(3 * i);
    const double cap = friction * fn;
    if (ft.norm() > cap) ft *= cap / ft.norm();
    F.segment<3>(3 * i) = fn * R[i].col(2) + ft(0) * R[i].col(0) + ft(1) * R[i].col(1);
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
