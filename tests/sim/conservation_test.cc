// Without contact, gravity and actuation, energy and momenta are conserved by the integrator.
#include <catch2/catch.hpp>

#include "sim/robot_energy.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

TEST_CASE("free-floating robot conserves energy and momenta", "[sim]") {
  SimConfig config;
  config.gravity_mps2 = 0.0;
  config.kp_Nm_per_rad = 0.0;
  config.kd_Nms_per_rad = 0.0;
  config.dt_s = 1e-4;
  const auto model = test::AnymalModel(config);
  const auto field = test::MakeField(3, 3, 1.0, [](double, double) { return -100.0; });
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0, 0, 1);
  s.v_GB_G = Vec3(0.3, -0.2, 0.1);
  s.w_GB_G = Vec3(0.5, -0.4, 0.8);
  s.joint_vel_rad_per_s = {1.0, -2.0, 3.0, -1.5, 2.5, -0.5, 0.8, 1.2, -2.2, -1.0, 0.6, 1.8};
  batch.SetInitialState(0, s);
  const RobotMomentum m0 = CalcRobotMomentum(*model, batch.data(0));
  REQUIRE(m0.kinetic_energy_J > 1.0);
  batch.StepPhysics(5000);  // 0.5 s
  const RobotMomentum m1 = CalcRobotMomentum(*model, batch.data(0));
  // Semi-implicit Euler at 0.1 ms: measured relative drifts 7e-5 (energy), 1.3e-4 and
  // 1.2e-4 (momenta); the bounds are 1e-3.
  CHECK(std::abs(m1.kinetic_energy_J - m0.kinetic_energy_J) < 1e-3 * m0.kinetic_energy_J);
  CHECK((m1.linear_momentum_G - m0.linear_momentum_G).norm() < 1e-3 * m0.linear_momentum_G.norm());
  CHECK((m1.angular_momentum_Cm_G - m0.angular_momentum_Cm_G).norm() <
        1e-3 * m0.angular_momentum_Cm_G.norm());
  // The centre of mass moves uniformly: p(t) = p(0) + P / m t.
  const Vec3 expected = m0.p_GCm_G + m0.linear_momentum_G / model->description.TotalMass() * 0.5;
  CHECK((m1.p_GCm_G - expected).norm() < 1e-4);
  WARN("relative drift over 0.5 s: energy "
       << (m1.kinetic_energy_J / m0.kinetic_energy_J - 1) << ", linear momentum "
       << (m1.linear_momentum_G - m0.linear_momentum_G).norm() / m0.linear_momentum_G.norm()
       << ", angular momentum "
       << (m1.angular_momentum_Cm_G - m0.angular_momentum_Cm_G).norm() /
              m0.angular_momentum_Cm_G.norm());
}

}  // namespace
}  // namespace mtac::sim
