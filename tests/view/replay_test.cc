// The replay's link poses are mtac's forward kinematics: the foot spheres placed by
// view::BodyPoses and view::RobotShapes from a base pose and DOF-order joint angles sit where the
// simulator found the feet (p_GF_G) for the same state.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "sim/initial_state.h"
#include "sim/robot_batch.h"
#include "sim/robot_model.h"
#include "view/replay.h"

namespace mtac::view {
namespace {

TEST_CASE("Replay link poses put the feet where the simulator has them", "[view]") {
  sim::SimConfig config;
  config.urdf = std::string(MTAC_SOURCE_DIR) + "/" + config.urdf;
  config.gravity_mps2 = 0.0;
  const auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config));
  terrain::Heightfield field;
  field.nx = field.ny = 3;
  field.cell_size_m = 1.0;
  field.origin_x_m = field.origin_y_m = -1.0;
  field.height_m.assign(9, -10.0f);
  sim::RobotBatch batch(model, &field, 1, 1);
  sim::InitialState s;
  s.p_GB_G = Eigen::Vector3d(0.3, -0.2, 1.0);
  s.q_GB = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized());
  s.joint_pos_rad = {0.1, 0.5, -0.9, -0.2, -0.3, 0.7, 0.15, 0.2, -1.1, 0.05, -0.6, 1.0};
  batch.SetInitialState(0, s);
  batch.StepPhysics(1);  // the simulator records the feet at the step start

  const std::vector<double> poses = BodyPoses(*model, s.p_GB_G, s.q_GB, s.joint_pos_rad);
  REQUIRE(poses.size() == 7u * model->num_bodies());
  int feet = 0;
  for (const ReplayShape& shape : RobotShapes(*model)) {
    if (shape.foot < 0) continue;
    ++feet;
    const double* X = poses.data() + 7 * shape.body;
    const Eigen::Quaterniond q_GB(X[3], X[4], X[5], X[6]);
    const Eigen::Vector3d p_GS_G =
        Eigen::Vector3d(X[0], X[1], X[2]) +
        q_GB * Eigen::Vector3d(shape.X_BS[0], shape.X_BS[1], shape.X_BS[2]);
    CHECK((p_GS_G - batch.data(0).p_GF_G[shape.foot]).norm() < 1e-6);
  }
  CHECK(feet == model->num_feet());
}

TEST_CASE("Replay shapes are the simulator's collision shapes", "[view]") {
  sim::SimConfig config;
  config.urdf = std::string(MTAC_SOURCE_DIR) + "/" + config.urdf;
  const sim::RobotModel model = sim::LoadRobotModel(config);
  const std::vector<ReplayShape> shapes = RobotShapes(model);
  int capsules = 0;
  for (const ReplayShape& s : shapes) capsules += s.capsule;
  int model_capsules = 0;
  for (const auto& s : model.description.shapes)
    model_capsules += s.kind == sim::CollisionShape::Kind::kCapsule;
  CHECK(capsules == model_capsules);
  CHECK(capsules > 0);
}

}  // namespace
}  // namespace mtac::view
