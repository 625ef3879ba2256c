// Standing, dropping and stair-edge support of ANYmal C under PD at the default pose.
#include <catch2/catch.hpp>

#include "core/rng.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

using test::AnymalModel;

TEST_CASE("standing robot carries its weight at the expected height", "[sim]") {
  const auto model = AnymalModel();
  const auto field = test::FlatField();
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0, 0, 0.56);
  batch.SetInitialState(0, s);
  batch.StepPhysics(static_cast<int>(2.0 / model->config.dt_s));
  const RobotData& d = batch.data(0);
  const double weight = model->description.TotalMass() * model->config.gravity_mps2;
  CHECK(test::SumFootFz(d) == Approx(weight).epsilon(0.01));
  // Sole 0.549 m below the base origin at the default pose, less the knee sag under load and the
  // contact compression (m g / 4k = 0.85 mm).
  CHECK(p_GB_G(d).z() == Approx(0.51).margin(0.02));
  const double z0 = p_GB_G(d).z();
  batch.StepPhysics(static_cast<int>(1.0 / model->config.dt_s));
  CHECK(std::abs(p_GB_G(batch.data(0)).z() - z0) < 1e-3);  // sub-millimetre creep over 1 s
  CHECK(v_GB_G(batch.data(0)).norm() < 1e-2);  // a lightly damped sway of a few mm/s remains (Kd 2)
}

}  // namespace
}  // namespace mtac::sim

namespace mtac::sim {
namespace {

TEST_CASE("dropped from 0.6 m the robot comes to rest without NaN or tunnelling", "[sim]") {
  const auto model = test::AnymalModel();
  const auto field = test::FlatField();
  RobotBatch batch(model, &field, 1, 1);  // default initial state: base at 0.6 m, default pose
  double lowest_sole = 1.0;
  for (int k = 0; k < 100; ++k) {  // 2 s
    batch.Step();
    for (const Vec3& p : batch.data(0).p_GF_G) lowest_sole = std::min(lowest_sole, p.z() - 0.03);
  }
  const RobotData& d = batch.data(0);
  for (double v : d.q) REQUIRE(std::isfinite(v));
  CHECK(lowest_sole > -0.02);  // impact at 1 m/s: about 1.2 cm of compression at k = 1.5e5 N/m
  CHECK(v_GB_G(d).norm() < 0.01);
  CHECK(p_GB_G(d).z() > 0.45);
  CHECK(test::SumFootFz(d) ==
        Approx(model->description.TotalMass() * model->config.gravity_mps2).epsilon(0.01));
}

TEST_CASE("on a stair edge a foot is carried by the upper step", "[sim]") {
  const auto model = test::AnymalModel();
  // A 0.1 m step up at x = 0.3 (2 cm cells): the front feet (x = 0.46) stand on it.
  const auto field =
      test::MakeField(151, 81, 0.02, [](double x, double) { return x > 0.3 ? 0.1 : 0.0; });
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0, 0, 0.62);
  s.q_GB = Eigen::AngleAxisd(-std::atan2(0.1, 0.92), Vec3::UnitY());  // nose up by the step
  batch.SetInitialState(0, s);
  for (int k = 0; k < 100; ++k) batch.Step();
  const RobotData& d = batch.data(0);
  for (int f : {0, 2}) {  // LF, RF on the upper step
    CHECK(d.p_GF_G[f].x() > 0.32);
    CHECK(d.p_GF_G[f].z() == Approx(0.1 + 0.03).margin(0.003));
    CHECK(d.foot_contact_force_G[f].z() > 50.0);
  }
  CHECK(test::SumFootFz(d) ==
        Approx(model->description.TotalMass() * model->config.gravity_mps2).epsilon(0.01));
}

}  // namespace
}  // namespace mtac::sim

namespace mtac::sim {
namespace {

TEST_CASE("violent random PD targets on bumpy ground stay finite at 5 ms", "[sim]") {
  const auto model = test::AnymalModel();
  Rng terrain_rng = MakeRng(5, "sim-test-bumps");
  auto field =
      test::MakeField(81, 81, 0.1, [&](double, double) { return terrain_rng.Uniform(0, 0.05); });
  RobotBatch batch(model, &field, 8, 1);
  for (int i = 0; i < 8; ++i) {
    InitialState s;
    s.p_GB_G = Vec3(-3.0 + i, 0.0, 0.65);
    batch.SetInitialState(i, s);
  }
  std::vector<double> action(12);
  for (int k = 0; k < 100; ++k) {  // 2 s; targets up to +-1.5 rad off the default pose
    for (int i = 0; i < 8; ++i) {
      Rng rng = MakeRng(11, "sim-test-violent", k * 8 + i);
      for (double& a : action) a = rng.Uniform(-3, 3);
      batch.SetAction(i, action.data());
    }
    batch.Step();
  }
  for (int i = 0; i < 8; ++i) {
    for (double v : batch.data(i).q) REQUIRE(std::isfinite(v));
    CHECK(v_GB_G(batch.data(i)).norm() < 10.0);
  }
}

}  // namespace
}  // namespace mtac::sim
