// Capsules against the slope-corrected mesh as capsules (TerrainSurface::TouchCapsule,
// contact.method.capsules "segment"): contacts wherever the segment comes within a radius of the
// mesh, not only where sample spheres sit.
#include <catch2/catch.hpp>

#include "sim/robot_batch.h"
#include "sim/terrain_surface.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

constexpr double kTread = 0.15f;  // the float height as stored
constexpr double kShankRadius = 0.0175;

struct StepSurface {
  terrain::Heightfield field = test::StepField();
  TerrainSurface surface{field, ContactConfig{}, 0.1};
  CapsuleContacts out;
};

TEST_CASE_METHOD(StepSurface,
                 "capsule: a riser nose between the old sample spheres gives a contact there",
                 "[sim]") {
  // A shank (radius 0.0175 m, 0.2 m) inclined 45 degrees up the step, its axis passing the
  // nose at 12.5 mm on the bisector, a quarter of its length from its lower end: between the
  // sample spheres at 0, 0.1 and 0.2 m that contact.capsule_sample_spacing_m 0.1 gives it.
  const Vec3 n = Vec3(-1, 0, 1).normalized(), axis = Vec3(1, 0, 1).normalized();
  const Vec3 nose(1.0, 1.05, kTread), P = nose + 0.0125 * n;
  const Vec3 a = P - 0.05 * axis, b = P + 0.15 * axis;
  const int num = surface.TouchCapsule(a, b, kShankRadius, out);
  REQUIRE(num == 1);
  CHECK(out[0].part == CapsuleTouch::kInterior);
  CHECK((out[0].contact.normal_G - n).norm() < 1e-6);
  CHECK(out[0].contact.penetration_m == Approx(kShankRadius - 0.0125).margin(1e-6));
  CHECK((out[0].centre_G - P).norm() < 1e-6);
  // The sampled spheres touch nothing there: the shank would rest on the nose with no force.
  SphereContacts spheres;
  for (double s : {0.0, 0.1, 0.2}) CHECK(surface.Touch(a + s * axis, kShankRadius, spheres) == 0);
}

TEST_CASE_METHOD(StepSurface, "capsule: lying flat on a tread it touches at its two ends only",
                 "[sim]") {
  // Along y on the upper tread, 1 mm deep: a plateau, carried by the two end spheres.
  const double z = kTread + kShankRadius - 0.001;
  const int num = surface.TouchCapsule(Vec3(1.5, 0.8, z), Vec3(1.5, 1.2, z), kShankRadius, out);
  REQUIRE(num == 2);
  CHECK(out[0].part == CapsuleTouch::kEndA);
  CHECK(out[1].part == CapsuleTouch::kEndB);
  for (int k = 0; k < 2; ++k) {
    CHECK((out[k].contact.normal_G - Vec3::UnitZ()).norm() < 1e-9);
    CHECK(out[k].contact.penetration_m == Approx(0.001).margin(1e-9));
  }
}

TEST_CASE_METHOD(StepSurface,
                 "capsule: across an edge, half on the tread, it touches at its end and the nose",
                 "[sim]") {
  // Horizontal along x, 1 mm into the upper tread, overhanging the drop by 0.1 m: the line
  // contact runs from the nose to the end, so its ends carry it: the end sphere and the nose.
  const double z = kTread + kShankRadius - 0.001;
  const int num = surface.TouchCapsule(Vec3(0.9, 1.05, z), Vec3(1.1, 1.05, z), kShankRadius, out);
  REQUIRE(num == 2);
  CHECK(out[0].part == CapsuleTouch::kEndB);
  CHECK(out[1].part == CapsuleTouch::kInterior);
  CHECK(out[1].centre_G.x() == Approx(1.0).margin(0.003));
  for (int k = 0; k < 2; ++k) {
    CHECK(out[k].contact.normal_G.z() > 0.999);
    CHECK(out[k].contact.penetration_m == Approx(0.001).margin(1e-6));
  }
}

TEST_CASE_METHOD(StepSurface, "capsule: in the inner corner each end touches tread and riser",
                 "[sim]") {
  // Along y in the corner of the lower tread and the riser, 1 mm into both.
  const double x = 1.0 - kShankRadius + 0.001, z = kShankRadius - 0.001;
  const int num = surface.TouchCapsule(Vec3(x, 0.8, z), Vec3(x, 1.2, z), kShankRadius, out);
  REQUIRE(num == 4);
  int up = 0, wall = 0;
  for (int k = 0; k < num; ++k) {
    CHECK(out[k].part != CapsuleTouch::kInterior);
    CHECK(out[k].contact.penetration_m == Approx(0.001).margin(1e-6));
    up += (out[k].contact.normal_G - Vec3::UnitZ()).norm() < 1e-6 ? 1 : 0;
    wall += (out[k].contact.normal_G - Vec3(-1, 0, 0)).norm() < 1e-6 ? 1 : 0;
  }
  CHECK(up == 2);
  CHECK(wall == 2);
}

TEST_CASE_METHOD(StepSurface, "capsule: a segment pushed into the nose is pushed out, not through",
                 "[sim]") {
  // The axis passes 5 mm inside the nose (both ends far from the mesh): one contact pushing
  // the capsule back out of the step, deeper than its radius.
  const Vec3 n = Vec3(-1, 0, 1).normalized(), axis = Vec3(1, 0, 1).normalized();
  const Vec3 P = Vec3(1.0, 1.05, kTread) - 0.005 * n;
  const int num = surface.TouchCapsule(P - 0.1 * axis, P + 0.1 * axis, kShankRadius, out);
  REQUIRE(num == 1);
  CHECK(out[0].part == CapsuleTouch::kInterior);
  CHECK(out[0].contact.penetration_m > kShankRadius);
  CHECK(out[0].contact.normal_G.dot(n) > 0.7);
}

// A 10 kg log (one capsule, radius 0.05 m, 0.4 m between cap centres) on flat ground.
struct LogRun {
  std::shared_ptr<const RobotModel> model;
  terrain::Heightfield field = test::FlatField();
  explicit LogRun(const std::string& capsules) {
    SimConfig config;
    config.urdf = test::SourcePath("tests/data/log.urdf");
    config.joint_names = {};
    config.default_joint_pos_rad = {};
    config.foot_links = {};
    config.contact.method.capsules = capsules;
    model = std::make_shared<const RobotModel>(LoadRobotModel(config));
  }
};

TEST_CASE("capsule: a log lying on a plane carries its weight on its two end contacts", "[sim]") {
  const LogRun run("segment");
  RobotBatch batch(run.model, &run.field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0, 0, 0.05);
  batch.SetInitialState(0, s);
  batch.StepPhysics(400);  // 2 s
  const RobotData& d = batch.data(0);
  const double weight_N = 10.0 * 9.81;
  CHECK(d.num_touching_points == 2);
  CHECK(d.body_contact_force_G[0].z() == Approx(weight_N).epsilon(1e-6));
  // Two contacts of stiffness k share the weight: each sinks mg / (2 k).
  const double k = run.model->config.contact.stiffness_N_per_m;
  CHECK(p_GB_G(d).z() == Approx(0.05 - weight_N / (2.0 * k)).margin(2e-6));
  CHECK(std::abs(q_GB(d).x()) + std::abs(q_GB(d).y()) < 1e-6);  // level
}

TEST_CASE("capsule: robot-info and the model list the capsule as the simulator collides it",
          "[sim]") {
  const LogRun segment("segment"), sampled("sampled_spheres");
  REQUIRE(segment.model->contact_points.size() == 3);  // two end spheres and the segment
  CHECK(segment.model->contact_points[2].kind == ContactPoint::Kind::kCapsuleSegment);
  CHECK(
      (segment.model->contact_points[2].p_BD_B - segment.model->contact_points[2].p_BC_B).norm() ==
      Approx(0.4));
  CHECK(sampled.model->contact_points.size() == 5);  // 0.4 m at 0.1 m spacing
}

}  // namespace
}  // namespace mtac::sim
