// MuJoCo behind a RobotBatch (mjsim/mujoco_physics.h): mtac's q, u layout mapped both ways, the
// contact outputs (the feet carry the robot's weight, no body contact while standing, foot
// centres where mtac's kinematics puts them), the moving height field window, and the same
// standing height as Simbody and as a MujocoRobot on a plane.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "anymal_test_util.h"
#include "heightfield_test_util.h"
#include "mjsim/mjcf.h"
#include "mjsim/mujoco_physics.h"
#include "sim/robot_batch.h"
#include "sim/robot_model.h"

namespace mtac::mjsim {
namespace {

std::shared_ptr<const sim::RobotModel> Anymal() { return testing::AnymalModel(); }

// A batch of `n` robots stepped by MuJoCo; `physics` keeps a pointer to the engine.
struct MujocoBatch {
  MujocoBatch(std::shared_ptr<const sim::RobotModel> robot, const terrain::Heightfield* field,
              int n, int threads = 1)
      : batch(robot, field, n, threads) {
    auto engine = std::make_unique<MujocoPhysics>(robot, batch.surface(), n);
    physics = engine.get();
    batch.set_external_physics(std::move(engine));
  }
  sim::RobotBatch batch;
  MujocoPhysics* physics = nullptr;
};

TEST_CASE("standing in a MuJoCo batch: the feet carry the weight at mtac's standing height",
          "[mjsim]") {
  const auto robot = Anymal();
  const terrain::Heightfield flat =
      testing::MakeField(101, 101, 0.1, [](double, double) { return 0.0; });
  MujocoBatch mj(robot, &flat, 1);
  sim::RobotBatch simbody(robot, &flat, 1, 1);
  sim::InitialState s;
  s.p_GB_G = sim::Vec3(0.2, -0.1, 0.56);
  mj.batch.SetInitialState(0, s);
  simbody.SetInitialState(0, s);
  const int steps = static_cast<int>(2.0 / robot->config.dt_s);
  mj.batch.StepPhysics(steps);
  simbody.StepPhysics(steps);
  const sim::RobotData& d = mj.batch.data(0);
  CHECK(d.num_steps == steps);
  CHECK(d.time_s == Approx(2.0));
  const double z = sim::p_GB_G(d).z(), simbody_z = sim::p_GB_G(simbody.data(0)).z();
  INFO("MuJoCo " << z << " m, Simbody " << simbody_z << " m");
  CHECK(std::abs(z - simbody_z) < 0.005);
  // At rest the feet carry the robot's weight, straight up; nothing else touches.
  sim::Vec3 total = sim::Vec3::Zero();
  for (const sim::Vec3& F : d.foot_contact_force_G) {
    CHECK(F.z() > 0.0);
    total += F;
  }
  const double weight_N = robot->description.TotalMass() * robot->config.gravity_mps2;
  CHECK(total.z() == Approx(weight_N).epsilon(0.02));
  CHECK(total.head<2>().norm() < 0.02 * weight_N);
  for (const sim::Vec3& F : d.body_contact_force_G) CHECK(F.norm() == 0.0);
  CHECK(d.num_touching_points >= 4);
  // The foot centres are mtac's kinematics of the returned state (up to the last step's motion),
  // one radius above the ground.
  std::vector<double> joints(robot->num_joints);
  for (int j = 0; j < robot->num_joints; ++j) joints[j] = d.q[sim::RobotModel::kQBase + j];
  sim::Transform X_GB0 = sim::Transform::Identity();
  X_GB0.linear() = sim::q_GB(d).normalized().toRotationMatrix();
  X_GB0.translation() = sim::p_GB_G(d);
  const auto X_GB = sim::CalcBodyPoses(*robot, X_GB0, joints);
  for (int f = 0; f < robot->num_feet(); ++f) {
    const sim::ContactPoint& cp = robot->contact_points[robot->feet_point[f]];
    CHECK((d.p_GF_G[f] - X_GB[cp.body] * cp.p_BC_B).norm() < 1e-4);
    CHECK(d.p_GF_G[f].z() == Approx(cp.radius_m).margin(0.003));
  }
  CHECK(mj.physics->num_window_moves(0) == 1);
  CHECK(MujocoIdentity().rfind("mujoco 2.", 0) == 0);
}

TEST_CASE("a MuJoCo batch maps mtac's base velocities both ways and moves its window along",
          "[mjsim]") {
  const auto robot = Anymal();
  const terrain::Heightfield flat =
      testing::MakeField(161, 61, 0.1, [](double, double) { return 0.0; });
  MujocoBatch mj(robot, &flat, 1);
  // High above the ground, turned 90 degrees about x (so world and base axes differ), spinning
  // about the world z axis and moving along x: a free flight.
  sim::InitialState s;
  s.p_GB_G = sim::Vec3(-6.0, 0.0, 5.0);
  s.q_GB = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, sim::Vec3::UnitX()));
  s.v_GB_G = sim::Vec3(3.0, 0.0, 0.0);
  s.w_GB_G = sim::Vec3(0.0, 0.0, 1.0);
  mj.batch.SetInitialState(0, s);
  mj.batch.StepPhysics(1);
  const sim::RobotData& d = mj.batch.data(0);
  // One step: the world-frame spin barely changes (were w read in the base frame, it would point
  // along -y or +y).
  CHECK((sim::w_GB_G(d) - s.w_GB_G).norm() < 0.05);
  CHECK(sim::v_GB_G(d).x() == Approx(3.0).margin(0.05));
  CHECK(sim::v_GB_G(d).z() ==
        Approx(-robot->config.gravity_mps2 * robot->config.dt_s).margin(0.02));
  // 0.6 s of flight carries the base 1.8 m along x: the window follows (recentre beyond 0.75 m).
  const int steps = static_cast<int>(0.6 / robot->config.dt_s);
  for (int k = 1; k < steps; ++k) mj.batch.StepPhysics(1);
  CHECK(sim::p_GB_G(d).x() == Approx(-6.0 + 3.0 * 0.6).margin(0.05));
  CHECK(mj.physics->num_window_moves(0) >= 3);
  for (double x : d.q) CHECK(std::isfinite(x));
}

TEST_CASE("dropped onto a stair edge in a MuJoCo batch, the robot rests as in Simbody", "[mjsim]") {
  // mujoco_model_test's stair edge (a 0.1 m step up at x = 0.3, 2 cm cells), here through the
  // batch's moving 1 cm window: the front feet on the upper step, the hind feet below.
  const auto robot = Anymal();
  const terrain::Heightfield field =
      testing::MakeField(301, 301, 0.02, [](double x, double) { return x > 0.3 ? 0.1 : 0.0; });
  MujocoBatch mj(robot, &field, 1);
  sim::RobotBatch simbody(robot, &field, 1, 1);
  sim::InitialState s;
  s.p_GB_G = sim::Vec3(0, 0, 0.62);
  s.q_GB = Eigen::Quaterniond(Eigen::AngleAxisd(-std::atan2(0.1, 0.92), sim::Vec3::UnitY()));
  mj.batch.SetInitialState(0, s);
  simbody.SetInitialState(0, s);
  const int steps = static_cast<int>(5.0 / robot->config.dt_s);
  mj.batch.StepPhysics(steps);
  simbody.StepPhysics(steps);
  const sim::RobotData& d = mj.batch.data(0);
  INFO("MuJoCo base " << sim::p_GB_G(d).transpose() << ", Simbody "
                      << sim::p_GB_G(simbody.data(0)).transpose());
  CHECK(std::abs(sim::p_GB_G(d).x() - sim::p_GB_G(simbody.data(0)).x()) < 0.01);
  CHECK(std::abs(sim::p_GB_G(d).z() - sim::p_GB_G(simbody.data(0)).z()) < 0.003);
  int front_up = 0, hind_down = 0;
  for (int f = 0; f < robot->num_feet(); ++f) {
    const sim::Vec3& p = d.p_GF_G[f];
    front_up += p.x() > 0.32 && std::abs(p.z() - (0.1 + 0.03)) < 0.004;
    hind_down += p.x() < 0.0 && std::abs(p.z() - 0.03) < 0.004;
    CHECK(d.foot_contact_force_G[f].z() > 0.0);
  }
  CHECK(front_up == 2);
  CHECK(hind_down == 2);
}

TEST_CASE("the MuJoCo engine refuses a terrain smaller than its window", "[mjsim]") {
  const auto robot = Anymal();
  const terrain::Heightfield small =
      testing::MakeField(21, 21, 0.1, [](double, double) { return 0.0; });
  sim::RobotBatch batch(robot, &small, 1, 1);
  CHECK_THROWS_WITH(MujocoPhysics(robot, batch.surface(), 1),
                    Catch::Contains("smaller than one") && Catch::Contains("window"));
}

TEST_CASE("the MuJoCo engine's sampled spheres need a model with sampled spheres", "[mjsim]") {
  const auto robot = Anymal();  // the default method: capsules as capsules
  const terrain::Heightfield field =
      testing::MakeField(81, 81, 0.1, [](double, double) { return 0.0; });
  sim::RobotBatch batch(robot, &field, 1, 1);
  MujocoPhysicsOptions options;
  options.sampled_spheres = true;
  CHECK_THROWS_WITH(MujocoPhysics(robot, batch.surface(), 1, options),
                    Catch::Contains("contact.method.capsules sampled_spheres, got segment"));
}

TEST_CASE("a MuJoCo batch gives the same trajectories for any thread count", "[mjsim]") {
  const auto robot = Anymal();
  const terrain::Heightfield steps =
      testing::MakeField(121, 121, 0.05, [](double x, double) { return x > 0.3 ? 0.08 : 0.0; });
  const auto run = [&](int threads) {
    MujocoBatch mj(robot, &steps, 3, threads);
    for (int i = 0; i < 3; ++i) {
      sim::InitialState s;
      s.p_GB_G = sim::Vec3(0.1 * i, 0.4 * (i - 1), 0.62);
      mj.batch.SetInitialState(i, s);
    }
    mj.batch.StepPhysics(200);
    std::vector<double> q;
    for (int i = 0; i < 3; ++i)
      q.insert(q.end(), mj.batch.data(i).q.begin(), mj.batch.data(i).q.end());
    return q;
  };
  CHECK(run(1) == run(2));
}

}  // namespace
}  // namespace mtac::mjsim
