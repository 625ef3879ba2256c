// Standing, dropping and stair-edge support of ANYmal C under PD at the default pose.
#include <catch2/catch.hpp>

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
  CHECK(v_GB_G(batch.data(0)).norm() < 1e-3);
}

}  // namespace
}  // namespace mtac::sim
