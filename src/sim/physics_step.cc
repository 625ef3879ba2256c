#include "sim/physics_step.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/phase_profile.h"
#include "sim/joint_drive.h"

namespace mtac::sim {
namespace {

// 1. Loads the robot's coordinates and realises the kinematics, caching poses, velocities and the
// joint axes and origins in the world frame.
void LoadKinematics(const RobotModel& model, SimbodyInstance& inst, StepScratch& s,
                    const RobotData& data) {
  SimTK::State& state = inst.state;
  SimTK::Vector& Q = state.updQ();
  for (int i = 0; i < model.nq; ++i) Q[i] = data.q[i];
  SimTK::Vector& U = state.updU();
  for (int i = 0; i < model.nu; ++i) U[i] = data.u[i];
  inst.system.realize(state, SimTK::Stage::Velocity);
  const auto& d = model.description;
  for (int b = 0; b < model.num_bodies(); ++b) {
    const SimTK::Transform& X = inst.mobod[b].getBodyTransform(state);
    Mat3 R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = X.R().asMat33()(i, j);
    s.X_GB[b].linear() = R;
    s.X_GB[b].translation() = FromSimTK(X.p());
    const SimTK::SpatialVec& V = inst.mobod[b].getBodyVelocity(state);
    s.w_GB_G[b] = FromSimTK(V[0]);
    s.v_GB_G[b] = FromSimTK(V[1]);
  }
  for (int j = 0; j < model.num_joints; ++j) {
    const auto& joint = d.joints[j];
    const Transform X_GJ = s.X_GB[joint.parent_body] * joint.X_PJ;
    s.joint_axis_G[j] = X_GJ.linear() * joint.axis_J;
    s.joint_origin_G[j] = X_GJ.translation();
  }
}

// 2. Drive torques (joint_drive.h, advancing the actuator network's state), gravity and the
// contact-free acceleration.
void CalcFreeAcceleration(const RobotModel& model, SimbodyInstance& inst, StepScratch& s,
                          RobotData& data) {
  const SimConfig& cfg = model.config;
  s.mobility_forces = 0.0;
  std::array<double, kMaxCoordinates> error, rate;
  for (int j = 0; j < model.num_joints; ++j) {
    error[j] = data.joint_target_rad[j] - data.q[RobotModel::kQBase + j];
    rate[j] = data.u[RobotModel::kUBase + j];
  }
  DriveTorques(model, error.data(), rate.data(), data.actuator_state, data.joint_torque_Nm.data());
  for (int j = 0; j < model.num_joints; ++j)
    s.mobility_forces[RobotModel::kUBase + j] = data.joint_torque_Nm[j];
  s.body_forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  const SimTK::State& state = inst.state;
  for (int b = 0; b < model.num_bodies(); ++b) {
    const SimTK::MobilizedBody& mb = inst.mobod[b];
    const double mass = mb.getBodyMass(state);
    const Vec3 r_G = s.X_GB[b].linear() * FromSimTK(mb.getBodyMassCenterStation(state));
    const Vec3 f_G(0.0, 0.0, -cfg.gravity_mps2 * mass);
    s.body_forces[mb.getMobilizedBodyIndex()] =
        SimTK::SpatialVec(ToSimTK(r_G.cross(f_G)), ToSimTK(f_G));
  }
  inst.matter.calcResidualForceIgnoringConstraints(state, s.mobility_forces, s.body_forces,
                                                   s.zero_udot, s.residual);
  for (int k = 0; k < model.nu; ++k) s.vec_in[k] = -s.residual[k];
  inst.matter.multiplyByMInv(state, s.vec_in, s.udot_free);
}

// Station Jacobian rows (3 x nu) of world point p_G on body b into J.block(row, 0).
void StationJacobian(const RobotModel& model, const StepScratch& s, int b, const Vec3& p_G,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) {
  J.setZero();
  const Vec3 r = p_G - s.X_GB[0].translation();
  J.block<3, 3>(0, 0) << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;  // w x r = -[r]x w
  J.block<3, 3>(0, 3).setIdentity();
  for (int j : model.body_joint_chain[b])
    J.col(RobotModel::kUBase + j) = s.joint_axis_G[j].cross(p_G - s.joint_origin_G[j]);
}

// The mass matrix M = sum over bodies of m Jv^T Jv + Jw^T I_G Jw, Jv the Jacobian of the body's
// centre of mass and Jw of its angular velocity (in the coordinates u: w_GB_G, v_GB_G, joint
// rates), with the masses and central inertias of `inst` (its added base mass included).
void CalcMassMatrix(const RobotModel& model, const SimbodyInstance& inst, StepScratch& s) {
  const SimTK::State& state = inst.state;
  s.M.setZero(model.nu, model.nu);
  for (int b = 0; b < model.num_bodies(); ++b) {
    const SimTK::MobilizedBody& mb = inst.mobod[b];
    const SimTK::MassProperties& mp = mb.getBodyMassProperties(state);
    const Mat3& R = s.X_GB[b].linear();
    const Vec3 c_G = s.X_GB[b] * FromSimTK(mp.getMassCenter());
    StationJacobian(model, s, b, c_G, s.Jv);
    s.Jw.setZero(3, model.nu);
    s.Jw.leftCols<3>().setIdentity();
    for (int j : model.body_joint_chain[b]) s.Jw.col(RobotModel::kUBase + j) = s.joint_axis_G[j];
    const SimTK::Mat33 I = mp.calcCentralInertia().toMat33();
    Mat3 I_B;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) I_B(i, k) = I(i, k);
    const Mat3 I_G = R * I_B * R.transpose();
    s.M.noalias() += mp.getMass() * s.Jv.transpose() * s.Jv;
    s.M.noalias() += s.Jw.transpose() * I_G * s.Jw;
  }
}

// 3a. Finds the touches of all contact shapes (slots point * kMaxContactsPerSphere + k; a
// capsule's touches in the slots of its end and segment points), keeps the deepest
// kMaxContactPoints, deepest first, and fills their geometry into the problem.
int FindTouchingPoints(const RobotModel& model, const TerrainSurface& surface, StepScratch& s,
                       RobotData& data) {
  std::array<double, kMaxContactPoints> depth{};
  std::array<Vec3, kMaxContactPoints> centre_G{};
  int m = 0;
  const auto keep = [&](int slot_id, const SurfaceContact& touch, const Vec3& c_G) {
    const double pen = touch.penetration_m;
    int slot;  // keep the deepest kMaxContactPoints, sorted by depth
    if (m < kMaxContactPoints) {
      slot = m++;
    } else if (pen > depth[kMaxContactPoints - 1]) {
      slot = kMaxContactPoints - 1;
    } else {
      return;
    }
    while (slot > 0 && depth[slot - 1] < pen) {
      depth[slot] = depth[slot - 1];
      centre_G[slot] = centre_G[slot - 1];
      s.touching[slot] = s.touching[slot - 1];
      s.problem.normal_G[slot] = s.problem.normal_G[slot - 1];
      --slot;
    }
    depth[slot] = pen;
    centre_G[slot] = c_G;
    s.touching[slot] = slot_id;
    s.problem.normal_G[slot] = touch.normal_G;
  };
  SphereContacts touch;
  CapsuleContacts capsule;
  for (int c = 0; c < static_cast<int>(model.contact_points.size()); ++c) {
    const ContactPoint& cp = model.contact_points[c];
    if (cp.kind == ContactPoint::Kind::kCapsuleEnd) continue;  // its segment point finds them
    const Vec3 p_G = s.X_GB[cp.body] * cp.p_BC_B;
    if (cp.foot >= 0) data.p_GF_G[cp.foot] = p_G;
    if (cp.kind == ContactPoint::Kind::kCapsuleSegment) {
      // Parts kEndA, kEndB, kInterior are points c - 2, c - 1, c (robot_model.h).
      const int num = surface.TouchCapsule(p_G, s.X_GB[cp.body] * cp.p_BD_B, cp.radius_m, capsule);
      std::array<int, 3> k_of_part{};
      for (int k = 0; k < num; ++k) {
        const CapsuleTouch& t = capsule[k];
        const int point = c - 2 + t.part;
        keep(point * kMaxContactsPerSphere + k_of_part[t.part]++, t.contact, t.centre_G);
      }
      continue;
    }
    const int num_touches = surface.Touch(p_G, cp.radius_m, touch);
    for (int k = 0; k < num_touches; ++k) keep(c * kMaxContactsPerSphere + k, touch[k], p_G);
  }
  for (int i = 0; i < m; ++i) {
    const ContactPoint& cp = model.contact_points[ContactPointOfSlot(s.touching[i])];
    s.problem.penetration_m[i] = depth[i];
    const Vec3 p_G = centre_G[i] - cp.radius_m * s.problem.normal_G[i];
    s.station_B[i] = s.X_GB[cp.body].inverse() * p_G;
  }
  return m;
}

// 3b. Rebuilds the cached Delassus operator for the touching points plus all feet.
void RefreshDelassus(const RobotModel& model, SimbodyInstance& inst, StepScratch& s, int m,
                     RobotData& data) {
  int n = 0;
  auto add = [&](int point) {
    for (int i = 0; i < n; ++i)
      if (data.cached_points[i] == point) return;
    if (n < kMaxContactPoints) data.cached_points[n++] = point;
  };
  for (int i = 0; i < m; ++i) add(s.touching[i]);
  for (int f : model.feet_point) add(f * kMaxContactsPerSphere);
  data.num_cached_points = n;
  s.J.resize(3 * n, model.nu);
  for (int i = 0; i < n; ++i) {
    const ContactPoint& cp = model.contact_points[ContactPointOfSlot(data.cached_points[i])];
    const Vec3 p_G = i < m ? Vec3(s.X_GB[cp.body] * s.station_B[i])
                           : Vec3(s.X_GB[cp.body] * cp.p_BC_B - Vec3(0, 0, cp.radius_m));
    StationJacobian(model, s, cp.body, p_G, s.J.middleRows<3>(3 * i));
  }
  s.MinvJT.resize(model.nu, 3 * n);
  if (model.cholesky_solve) {
    // One mass matrix and its Cholesky factor for all 3n columns.
    CalcMassMatrix(model, inst, s);
    s.M_llt.compute(s.M);
    s.MinvJT = s.J.transpose();
    s.M_llt.solveInPlace(s.MinvJT);
  } else {
    for (int col = 0; col < 3 * n; ++col) {
      for (int k = 0; k < model.nu; ++k) s.vec_in[k] = s.J(col, k);
      inst.matter.multiplyByMInv(inst.state, s.vec_in, s.vec_out);
      for (int k = 0; k < model.nu; ++k) s.MinvJT(k, col) = s.vec_out[k];
    }
  }
  data.delassus.resize(3 * n, 3 * n);
  data.delassus.noalias() = s.J * s.MinvJT;
  data.minv_jt = s.MinvJT;
  data.delassus_age = 0;
  ++s.work.delassus_refreshes;
  s.work.minv_columns += 3 * n;
}

// 3. Contact forces and the total acceleration s.udot.
void ApplyContact(const RobotModel& model, const TerrainSurface& surface, SimbodyInstance& inst,
                  StepScratch& s, RobotData& data) {
  for (auto& f : data.body_contact_force_G) f.setZero();
  for (auto& f : data.foot_contact_force_G) f.setZero();
  int m = 0;
  {
    const ScopedThreadTime timer(s.contact_geometry_s);
    m = FindTouchingPoints(model, surface, s, data);
  }
  data.num_touching_points = m;
  s.work.touching_points += m;
  s.udot = s.udot_free;
  if (m == 0) {
    std::fill(data.was_touching.begin(), data.was_touching.end(), 0);
    return;
  }
  ++s.work.steps_in_contact;
  const bool implicit = model.implicit_contact;
  ContactProblem& p = s.problem;
  p.num_points = m;
  std::array<int, kMaxContactPoints> slots{};
  if (implicit) {
    // Position of each touching point in the cached set (-1: absent -> refresh).
    std::array<int, kMaxContactPoints> slot{};
    const ContactConfig& cc = model.config.contact;
    bool complete = data.delassus_age < cc.delassus_refresh_steps;
    // Fast motion makes the cached operator stale sooner: bound the rotation since the refresh.
    double rate = w_GB_G(data).norm();
    for (int j = 0; j < model.num_joints; ++j)
      rate = std::max(rate, std::abs(data.u[RobotModel::kUBase + j]));
    complete &= rate * data.delassus_age * model.config.dt_s <= cc.delassus_max_rotation_rad;
    for (int i = 0; i < m; ++i) complete &= data.was_touching[s.touching[i]] != 0;  // new contact
    for (int i = 0; i < m && complete; ++i) {
      slot[i] = -1;
      for (int k = 0; k < data.num_cached_points; ++k)
        if (data.cached_points[k] == s.touching[i]) slot[i] = k;
      complete = slot[i] >= 0;
    }
    if (!complete) {
      RefreshDelassus(model, inst, s, m, data);
      for (int i = 0; i < m; ++i) slot[i] = i;  // touching points lead the cached set
    }
    p.A.resize(3 * m, 3 * m);
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < m; ++k)
        p.A.block<3, 3>(3 * i, 3 * k) = data.delassus.block<3, 3>(3 * slot[i], 3 * slot[k]);
    slots = slot;
  }
  s.J.resize(3 * m, model.nu);
  for (int i = 0; i < m; ++i) {
    const int b = model.contact_points[ContactPointOfSlot(s.touching[i])].body;
    StationJacobian(model, s, b, s.X_GB[b] * s.station_B[i], s.J.middleRows<3>(3 * i));
  }
  const double dt = model.config.dt_s;
  for (int k = 0; k < model.nu; ++k)
    s.u_free[k] = data.u[k] + (implicit ? dt * s.udot_free[k] : 0.0);
  p.v_free.resize(3 * m);
  p.v_free.noalias() = s.J * s.u_free;
  if (implicit) {
    const auto solve = model.cholesky_solve ? SolveImplicitContactCholesky : SolveImplicitContact;
    const int64_t solves = solve(p, model.config.contact, data.friction, dt, s.F);
    s.work.solves += solves;
    s.work.solve_rows_cubed += solves * (3 * m) * (3 * m) * (3 * m);
  } else {
    CalcExplicitContact(p, model.config.contact, data.friction, s.F);
  }
  // udot = udot_free + M^-1 J^T F, with the cached M^-1 J^T that the solve used: applying the
  // forces through the same operator keeps the solve's end-of-step velocities (with a fresh
  // M^-1 J^T against a stale A the feet chatter at 5 ms). The explicit law uses the exact one.
  if (implicit) {
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < model.nu; ++k)
        s.udot[k] += data.minv_jt.row(k).segment<3>(3 * slots[i]).dot(s.F.segment<3>(3 * i));
  } else {
    for (int k = 0; k < model.nu; ++k) s.vec_in[k] = s.J.col(k).dot(s.F);
    inst.matter.multiplyByMInv(inst.state, s.vec_in, s.vec_out);
    s.udot += s.vec_out;
  }
  std::fill(data.was_touching.begin(), data.was_touching.end(), 0);
  for (int i = 0; i < m; ++i) {
    const ContactPoint& cp = model.contact_points[ContactPointOfSlot(s.touching[i])];
    data.was_touching[s.touching[i]] = 1;
    const Vec3 f = s.F.segment<3>(3 * i);
    if (cp.foot >= 0)
      data.foot_contact_force_G[cp.foot] += f;
    else
      data.body_contact_force_G[cp.body] += f;
  }
}

}  // namespace

StepScratch MakeStepScratch(const RobotModel& model) {
  StepScratch s;
  const int nu = model.nu, nb = model.num_bodies();
  for (SimTK::Vector* v : {&s.mobility_forces, &s.zero_udot, &s.residual, &s.udot_free, &s.udot,
                           &s.vec_in, &s.vec_out})
    v->resize(nu), *v = 0.0;
  s.qdot.resize(model.nq);
  s.body_forces.resize(nb + 1);  // indexed by MobilizedBodyIndex; Ground is 0
  s.X_GB.assign(nb, Transform::Identity());
  s.w_GB_G.assign(nb, Vec3::Zero());
  s.v_GB_G.assign(nb, Vec3::Zero());
  s.joint_axis_G.assign(model.num_joints, Vec3::Zero());
  s.joint_origin_G.assign(model.num_joints, Vec3::Zero());
  s.J.resize(kMaxContactRows, nu);
  s.MinvJT.resize(nu, kMaxContactRows);
  s.u_free.resize(nu);
  s.Jv.resize(3, nu);
  s.Jw.resize(3, nu);
  s.M.setIdentity(nu, nu);
  s.M_llt.compute(s.M);
  return s;
}

void StepRobot(const RobotModel& model, const TerrainSurface& surface, SimbodyInstance& inst,
               StepScratch& s, RobotData& data) {
  ++s.work.physics_steps;
  LoadKinematics(model, inst, s, data);
  CalcFreeAcceleration(model, inst, s, data);
  ApplyContact(model, surface, inst, s, data);
  ++data.delassus_age;
  // 4. Semi-implicit Euler.
  const double dt = model.config.dt_s;
  for (int k = 0; k < model.nu; ++k) s.vec_in[k] = data.u[k] + dt * s.udot[k];
  inst.matter.multiplyByN(inst.state, false, s.vec_in, s.qdot);
  for (int k = 0; k < model.nu; ++k) data.u[k] = s.vec_in[k];
  for (int k = 0; k < model.nq; ++k) data.q[k] += dt * s.qdot[k];
  const double norm = std::sqrt(data.q[0] * data.q[0] + data.q[1] * data.q[1] +
                                data.q[2] * data.q[2] + data.q[3] * data.q[3]);
  for (int k = 0; k < 4; ++k) data.q[k] /= norm;
  data.time_s += dt;
  ++data.num_steps;
}

}  // namespace mtac::sim
