// A sled on four sphere feet on an inclined plane: slides when tan(theta) > mu, holds below.
#include <catch2/catch.hpp>

#include "sim_test_util.h"

namespace mtac::sim {
namespace {

struct SlopeRun {
  double displacement_m;  // along the slope over the measured second
  double acceleration_mps2;
};

SlopeRun RunSled(double slope_rad, double mu) {
  SimConfig config;
  config.urdf = test::SourcePath("tests/data/sled.urdf");
  config.joint_names = {};
  config.default_joint_pos_rad = {};
  config.foot_links = {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"};
  const auto model = std::make_shared<const RobotModel>(LoadRobotModel(config));
  const double t = std::tan(slope_rad);
  const auto field = test::MakeField(81, 21, 0.1, [t](double x, double) { return t * x; });
  RobotBatch batch(model, &field, 1, 1);
  batch.SetFriction(0, mu);
  InitialState s;
  s.q_GB = Eigen::AngleAxisd(-slope_rad, Vec3::UnitY());       // body x along the slope
  s.p_GB_G = Vec3(0, 0, 0.13 / std::cos(slope_rad) - 0.0005);  // feet just touching
  batch.SetInitialState(0, s);
  const int steps_per_s = static_cast<int>(1.0 / model->config.dt_s);
  batch.StepPhysics(steps_per_s / 5);  // settle 0.2 s
  const Vec3 dir(std::cos(slope_rad), 0, std::sin(slope_rad));
  const double x0 = p_GB_G(batch.data(0)).dot(dir), v0 = v_GB_G(batch.data(0)).dot(dir);
  batch.StepPhysics(steps_per_s);
  const double x1 = p_GB_G(batch.data(0)).dot(dir), v1 = v_GB_G(batch.data(0)).dot(dir);
  return {x1 - x0, v1 - v0};
}

TEST_CASE("slope steeper than atan(mu) slides, shallower holds", "[sim]") {
  const double mu = 0.5, critical = std::atan(mu);
  const SlopeRun hold = RunSled(0.8 * critical, mu);
  CHECK(std::abs(hold.displacement_m) < 1e-3);
  const double steep = 1.2 * critical;
  const SlopeRun slide = RunSled(steep, mu);
  const double expected = -9.81 * (std::sin(steep) - mu * std::cos(steep));  // downhill is -x
  CHECK(slide.acceleration_mps2 == Approx(expected).epsilon(0.05));
  CHECK(slide.displacement_m < -0.1);
}

}  // namespace
}  // namespace mtac::sim
