// URDF loading: fixed-joint merging against hand-computed values, the ANYmal C values of
// docs/previous_work.md (section 6), bad input.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.h"
#include "sim/robot_info.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("fixed joints merge mass, COM and inertia as computed by hand", "[sim]") {
  const RobotDescription r = LoadUrdf(test::SourcePath("tests/data/two_link.urdf"));
  REQUIRE(r.bodies.size() == 2);
  REQUIRE(r.joints.size() == 1);
  // trunk 2 kg, COM (0.1, 0, 0), diag(0.01, 0.02, 0.03); payload 1 kg at (0, 0.1, 0.2) after the
  // 90 degree yaw, inertia diag(0.005, 0.004, 0.006) in trunk axes.
  const MassProperties& base = r.bodies[0].mass;
  CHECK(base.mass_kg == Approx(3.0));
  CHECK(base.p_BCm_B.x() == Approx(0.2 / 3));
  CHECK(base.p_BCm_B.y() == Approx(0.1 / 3));
  CHECK(base.p_BCm_B.z() == Approx(0.2 / 3));
  // Parallel axis: trunk offset (1, -1, -2)/30, payload (-2, 2, 4)/30 from the merged COM.
  CHECK(base.I_Bcm_B(0, 0) == Approx(0.01 + 0.005 + 30.0 / 900));
  CHECK(base.I_Bcm_B(1, 1) == Approx(0.02 + 0.004 + 30.0 / 900));
  CHECK(base.I_Bcm_B(2, 2) == Approx(0.03 + 0.006 + 12.0 / 900));
  CHECK(base.I_Bcm_B(0, 1) == Approx(6.0 / 900));
  CHECK(base.I_Bcm_B(0, 2) == Approx(12.0 / 900));
  CHECK(base.I_Bcm_B(1, 2) == Approx(-12.0 / 900));
  // leg 0.5 kg at z -0.1 plus foot 0.1 kg at z -0.2
  const MassProperties& leg = r.bodies[1].mass;
  CHECK(leg.mass_kg == Approx(0.6));
  CHECK(leg.p_BCm_B.z() == Approx(-0.07 / 0.6));
  CHECK(leg.I_Bcm_B(0, 0) ==
        Approx(0.001 + 0.00001 + 0.5 * std::pow(0.1 / 6, 2) + 0.1 * std::pow(0.5 / 6, 2)));
  CHECK(r.TotalMass() == Approx(3.6));
  CHECK(r.joints[0].axis_J.y() == Approx(std::sqrt(0.5)));
  CHECK(r.joints[0].X_PJ.translation().x() == Approx(0.3));
  CHECK(r.BodyOfLink("foot") == 1);
  REQUIRE(r.shapes.size() == 2);
  CHECK(r.shapes[0].kind == CollisionShape::Kind::kCapsule);
  CHECK(r.shapes[1].X_BS.translation().z() == Approx(-0.2));
}

TEST_CASE("ANYmal C URDF reproduces the facts' mass, feet and standing height", "[sim]") {
  const auto model = test::AnymalModel();
  CHECK(model->description.bodies.size() == 13);
  CHECK(model->description.TotalMass() == Approx(52.135).margin(5e-4));
  CHECK(model->description.bodies[0].mass.mass_kg == Approx(26.37317).margin(1e-5));
  CHECK(CalcSoleDepth(*model, model->default_joint_pos_rad) == Approx(0.549).margin(0.001));
  const auto X_GB = CalcBodyPoses(*model, Transform::Identity(), std::vector<double>(12, 0.0));
  const ContactPoint& lf = model->contact_points[model->feet_point[0]];
  const Vec3 p = X_GB[lf.body] * lf.p_BC_B;
  CHECK(p.x() == Approx(0.44775).margin(1e-4));
  CHECK(p.y() == Approx(0.30116).margin(1e-4));
  CHECK(p.z() == Approx(-0.60047).margin(1e-4));
  std::ostringstream info;
  RunRobotInfo(test::SourcePath("configs/robots/anymal_c.urdf"), info);
  CHECK_THAT(info.str(), Contains("total mass 52.135 kg"));
  CHECK_THAT(info.str(), Contains("DOF order (12): LF_HAA LF_HFE LF_KFE LH_HAA"));
}

TEST_CASE("bad robot descriptions give one-line errors naming the file", "[sim]") {
  CHECK_THROWS_WITH(LoadUrdf("/nonexistent/robot.urdf"),
                    "/nonexistent/robot.urdf: cannot open URDF file");
  CHECK_THROWS_WITH(ParseUrdf("<robot name='x'><link name='a'>", "bad.urdf"),
                    "bad.urdf: not a valid URDF (urdfdom could not parse it)");
  const RobotDescription two = LoadUrdf(test::SourcePath("tests/data/two_link.urdf"));
  SimConfig config;  // ANYmal's 12 joints and four feet
  CHECK_THROWS_WITH(BuildRobotModel(two, config),
                    Contains("has 1 revolute joints but sim.joint_names lists 12"));
  config.joint_names = {"knee"};
  config.default_joint_pos_rad = {0.0};
  CHECK_THROWS_WITH(BuildRobotModel(two, config),
                    Contains("sim.joint_names[0]: no revolute joint named 'knee'"));
  config.joint_names = {"hinge"};
  CHECK_THROWS_WITH(BuildRobotModel(two, config),
                    Contains("sim.foot_links[0]: no link 'LF_FOOT' with a collision sphere"));
  config.foot_links = {"foot"};
  CHECK(BuildRobotModel(two, config).num_feet() == 1);
}

TEST_CASE("robot-info falls back to the URDF's joint order for other robots", "[sim]") {
  std::ostringstream info;
  RunRobotInfo(test::SourcePath("tests/data/sled.urdf"), info);
  CHECK_THAT(info.str(), Contains("using the URDF's joint order"));
  CHECK_THAT(info.str(), Contains("total mass 10.400 kg"));
  CHECK_THAT(info.str(), Contains("FL_FOOT"));
  CHECK_THROWS_WITH(RunRobotInfo("/nonexistent.urdf", info), Contains("cannot open URDF file"));
}

}  // namespace
}  // namespace mtac::sim
