// Joint axes and Simbody's kinematics against mtac's own forward kinematics.
#include <catch2/catch.hpp>

#include "sim_test_util.h"

namespace mtac::sim {
namespace {

TEST_CASE("joint axes: HAA +x, HFE and KFE +y; positive HFE swings every foot back", "[sim]") {
  const auto model = test::AnymalModel();
  const auto& d = model->description;
  const std::vector<double> zero(12, 0.0);
  const auto X0 = CalcBodyPoses(*model, Transform::Identity(), zero);
  for (int leg = 0; leg < 4; ++leg) {
    for (int k = 0; k < 3; ++k) {
      const int j = model->dof_joint[3 * leg + k];
      const Vec3 axis_G =
          (X0[d.joints[j].parent_body] * d.joints[j].X_PJ).linear() * d.joints[j].axis_J;
      const Vec3 expected = k == 0 ? Vec3::UnitX() : Vec3::UnitY();
      CHECK((axis_G - expected).norm() < 1e-5);
    }
    std::vector<double> q = zero;
    q[model->dof_joint[3 * leg + 1]] = 0.2;  // HFE
    const auto X1 = CalcBodyPoses(*model, Transform::Identity(), q);
    const ContactPoint& foot = model->contact_points[model->feet_point[leg]];
    CHECK((X1[foot.body] * foot.p_BC_B).x() < (X0[foot.body] * foot.p_BC_B).x() - 0.05);
  }
}

TEST_CASE("Simbody's foot positions equal mtac's forward kinematics", "[sim]") {
  SimConfig config;
  config.gravity_mps2 = 0.0;
  const auto model = test::AnymalModel(config);
  const auto field = test::MakeField(3, 3, 1.0, [](double, double) { return -10.0; });
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0.3, -0.2, 1.0);
  s.q_GB = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized());
  s.joint_pos_rad = {0.1, 0.5, -0.9, -0.2, -0.3, 0.7, 0.15, 0.2, -1.1, 0.05, -0.6, 1.0};
  batch.SetInitialState(0, s);
  batch.StepPhysics(1);  // records the feet at the step start
  Transform X_GB0 = Transform::Identity();
  X_GB0.linear() = s.q_GB.toRotationMatrix();
  X_GB0.translation() = s.p_GB_G;
  std::vector<double> q(12);
  for (int dof = 0; dof < 12; ++dof) q[model->dof_joint[dof]] = s.joint_pos_rad[dof];
  const auto X = CalcBodyPoses(*model, X_GB0, q);
  for (int f = 0; f < 4; ++f) {
    const ContactPoint& foot = model->contact_points[model->feet_point[f]];
    CHECK((batch.data(0).p_GF_G[f] - X[foot.body] * foot.p_BC_B).norm() < 1e-9);
  }
}

}  // namespace
}  // namespace mtac::sim
