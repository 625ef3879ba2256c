// The MuJoCo model generated from mtac's RobotModel is the same robot as the Simbody one: total
// mass, centre of mass and joint order; standing under PD at the same height.
#include <catch2/catch.hpp>

#include <memory>

#include "anymal_test_util.h"
#include "heightfield_test_util.h"
#include "mjsim/mjcf.h"
#include "mjsim/mjcf_terrain.h"
#include "mjsim/mujoco_model.h"
#include "mjsim/mujoco_robot.h"
#include "sim/robot_batch.h"
#include "sim/robot_model.h"
#include "terrain/collision_mesh.h"
#include "terrain/heightfield.h"
#include "terrain/mesh_raster.h"

namespace mtac::mjsim {
namespace {

std::shared_ptr<const sim::RobotModel> Anymal() { return testing::AnymalModel(); }

// mtac's own centre of mass at the default pose with the base at p (no Simbody).
sim::Vec3 MtacCentreOfMass(const sim::RobotModel& robot, const sim::Vec3& p) {
  sim::Transform X_GB0 = sim::Transform::Identity();
  X_GB0.translation() = p;
  const auto X_GB = sim::CalcBodyPoses(robot, X_GB0, robot.default_joint_pos_rad);
  sim::Vec3 sum = sim::Vec3::Zero();
  double mass = 0.0;
  for (int b = 0; b < robot.num_bodies(); ++b) {
    const sim::MassProperties& m = robot.description.bodies[b].mass;
    sum += m.mass_kg * (X_GB[b] * m.p_BCm_B);
    mass += m.mass_kg;
  }
  return sum / mass;
}

TEST_CASE("the MuJoCo robot has mtac's mass, centre of mass and joint order", "[mjsim]") {
  const auto robot = Anymal();
  const auto model = BuildMujocoModel(*robot, MakeMjcf(*robot));
  MujocoRobot r(model, robot);
  CHECK(r.total_mass_kg() == Approx(robot->description.TotalMass()).epsilon(1e-12));
  CHECK(r.total_mass_kg() == Approx(52.135).epsilon(1e-4));
  const sim::Vec3 p(0.3, -0.2, 0.7);
  r.Reset(p, Eigen::Quaterniond::Identity());
  CHECK((r.p_GCm_G() - MtacCentreOfMass(*robot, p)).norm() < 1e-9);
  // DOF order: MuJoCo's joint of DOF d is config.joint_names[d], and each holds its default angle.
  const mjModel* m = model->get();
  for (int dof = 0; dof < robot->num_dofs(); ++dof) {
    const int j = mj_name2id(m, mjOBJ_JOINT, robot->config.joint_names[dof].c_str());
    REQUIRE(j >= 0);
    CHECK(m->jnt_qposadr[j] == model->qpos_of_dof(dof));
    CHECK(r.joint_pos_rad(dof) == robot->config.default_joint_pos_rad[dof]);
  }
  // The feet's sphere centres where mtac's kinematics puts them.
  sim::Transform X_GB0 = sim::Transform::Identity();
  X_GB0.translation() = p;
  const auto X_GB = sim::CalcBodyPoses(*robot, X_GB0, robot->default_joint_pos_rad);
  for (int f = 0; f < robot->num_feet(); ++f) {
    const sim::ContactPoint& cp = robot->contact_points[robot->feet_point[f]];
    const sim::Vec3 expected = X_GB[cp.body] * cp.p_BC_B;
    double nearest = 1e9;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_type[g] == mjGEOM_SPHERE)
        nearest = std::min(
            nearest, (Eigen::Map<const sim::Vec3>(r.data()->geom_xpos + 3 * g) - expected).norm());
    CHECK(nearest < 1e-9);
  }
}

TEST_CASE("with sampled spheres the MuJoCo robot's capsules are the model's sample spheres",
          "[mjsim]") {
  sim::SimConfig config;
  config.urdf = std::string(MTAC_SOURCE_DIR) + "/configs/robots/anymal_c.urdf";
  config.contact.method = sim::ContactMethodConfig::Legacy();
  const auto robot = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config));
  MjcfOptions options;
  const auto capsules_model = BuildMujocoModel(*robot, MakeMjcf(*robot, options));
  const mjModel* capsules = capsules_model->get();
  options.sampled_spheres = true;
  const auto spheres_model = BuildMujocoModel(*robot, MakeMjcf(*robot, options));
  const mjModel* spheres = spheres_model->get();
  const auto count = [](const mjModel* m, int type) {
    int n = 0;
    for (int g = 0; g < m->ngeom; ++g) n += m->geom_type[g] == type;
    return n;
  };
  int num_capsules = 0;
  for (const sim::CollisionShape& shape : robot->description.shapes)
    num_capsules += shape.kind == sim::CollisionShape::Kind::kCapsule;
  // The feet and each capsule's samples (base 9, thigh 2, shank 3 per leg): 33 contact points.
  CHECK(count(capsules, mjGEOM_CAPSULE) == num_capsules);
  CHECK(count(capsules, mjGEOM_SPHERE) == 4);
  CHECK(count(spheres, mjGEOM_CAPSULE) == 0);
  CHECK(count(spheres, mjGEOM_SPHERE) == static_cast<int>(robot->contact_points.size()));
  CHECK(robot->contact_points.size() == 33);
  // Each sample sphere sits at its contact point in its body.
  for (const sim::ContactPoint& p : robot->contact_points) {
    double nearest = 1e9;
    for (int g = 0; g < spheres->ngeom; ++g)
      if (spheres->geom_type[g] == mjGEOM_SPHERE &&
          std::abs(spheres->geom_size[3 * g] - p.radius_m) < 1e-12)
        nearest = std::min(
            nearest, (Eigen::Map<const sim::Vec3>(spheres->geom_pos + 3 * g) - p.p_BC_B).norm());
    CHECK(nearest < 1e-9);
  }
}

TEST_CASE("standing under PD, the MuJoCo robot settles within 5 mm of the Simbody height",
          "[mjsim]") {
  const auto robot = Anymal();
  MjcfOptions options;
  options.ground_plane = true;
  MujocoRobot r(BuildMujocoModel(*robot, MakeMjcf(*robot, options)), robot);
  r.Reset(sim::Vec3(0, 0, 0.56), Eigen::Quaterniond::Identity());
  const int steps = static_cast<int>(2.0 / robot->config.dt_s);
  r.StepPhysics(steps);
  const terrain::Heightfield flat =
      testing::MakeField(41, 41, 0.1, [](double, double) { return 0.0; });
  sim::RobotBatch batch(robot, &flat, 1, 1);
  sim::InitialState s;
  s.p_GB_G = sim::Vec3(0, 0, 0.56);
  batch.SetInitialState(0, s);
  batch.StepPhysics(steps);
  const double simbody_z = sim::p_GB_G(batch.data(0)).z();
  INFO("MuJoCo " << r.p_GB_G().z() << " m, Simbody " << simbody_z << " m");
  CHECK(std::abs(r.p_GB_G().z() - simbody_z) < 0.005);
  CHECK(std::abs(r.p_GB_G().x()) < 0.01);
}

TEST_CASE("an MJCF that MuJoCo cannot compile is an error naming the source and MuJoCo's reason",
          "[mjsim]") {
  const auto robot = Anymal();
  std::string xml = MakeMjcf(*robot);
  xml.replace(xml.find("type=\"hinge\""), 12, "type=\"hingy\"");
  CHECK_THROWS_WITH(
      MujocoModel(xml, *robot, "x.xml"),
      Catch::Contains("x.xml: MuJoCo cannot compile the model:") && Catch::Contains("hingy"));
}

}  // namespace
}  // namespace mtac::mjsim

namespace mtac::mjsim {
namespace {

TEST_CASE("dropped onto a stair edge, the MuJoCo robot rests on the upper step as in Simbody",
          "[mjsim]") {
  const auto robot = Anymal();
  // As sim/standing_test: a 0.1 m step up at x = 0.3 (2 cm cells), the front feet (x = 0.45)
  // above it; MuJoCo's terrain is the collision mesh sampled every 5 mm.
  const terrain::Heightfield field =
      testing::MakeField(151, 81, 0.02, [](double x, double) { return x > 0.3 ? 0.1 : 0.0; });
  const terrain::CollisionMesh mesh = terrain::BuildCollisionMesh(field, 0.75, 0.1);
  const terrain::Heightfield fine =
      terrain::RasterizeCollisionMesh(mesh, -1.5, -0.8, 1.5, 0.8, 0.005);
  const MujocoTerrain t = MakeHeightFieldTerrain(fine, 1.0);
  MjcfOptions options;
  options.asset_xml = t.asset_xml;
  options.terrain_xml = t.worldbody_xml;
  const auto model = BuildMujocoModel(*robot, MakeMjcf(*robot, options), {t.data});
  MujocoRobot r(model, robot);
  const sim::Vec3 p0(0, 0, 0.62);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(-std::atan2(0.1, 0.92), sim::Vec3::UnitY()));
  r.Reset(p0, q0);
  sim::RobotBatch batch(robot, &field, 1, 1);
  sim::InitialState s;
  s.p_GB_G = p0;
  s.q_GB = q0;
  batch.SetInitialState(0, s);
  // Both rock fore and aft in the legs' lightly damped PD mode (Kd 2), in step: 5 s.
  const int steps = static_cast<int>(5.0 / robot->config.dt_s);
  r.StepPhysics(steps);
  batch.StepPhysics(steps);
  const sim::RobotData& d = batch.data(0);
  INFO("MuJoCo base " << r.p_GB_G().transpose() << ", Simbody " << sim::p_GB_G(d).transpose());
  CHECK(std::abs(r.p_GB_G().x() - sim::p_GB_G(d).x()) < 0.01);
  CHECK(std::abs(r.p_GB_G().z() - sim::p_GB_G(d).z()) < 0.003);
  double speed = 0.0;
  for (int k = 0; k < 3; ++k) speed = std::max(speed, std::abs(r.data()->qvel[k]));
  CHECK(speed < 0.015);
  // The front feet stand on the upper step, the hind feet on the lower ground.
  int front_up = 0, hind_down = 0;
  for (int g = 0; g < model->get()->ngeom; ++g) {
    if (model->get()->geom_type[g] != mjGEOM_SPHERE) continue;
    const double x = r.data()->geom_xpos[3 * g], z = r.data()->geom_xpos[3 * g + 2];
    front_up += x > 0.32 && std::abs(z - (0.1 + 0.03)) < 0.004;
    hind_down += x < 0.0 && std::abs(z - 0.03) < 0.004;
  }
  CHECK(front_up == 2);
  CHECK(hind_down == 2);
}

}  // namespace
}  // namespace mtac::mjsim
