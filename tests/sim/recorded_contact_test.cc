// The Cholesky contact solve against the reference LU solve on contact problems recorded from a
// simulated robot. Compiled as C++17: it includes Simbody (physics_step.h; src/sim/CMakeLists.txt).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "sim/implicit_contact.h"
#include "sim/physics_step.h"
#include "sim/simbody_instance.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

double MaxAbsDiff(const ContactVector& a, const ContactVector& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

double MaxAbs(const ContactVector& a) { return a.cwiseAbs().maxCoeff(); }

// Contact problems recorded from stepping ANYmal C (capsules as capsules, the reference solve in
// the loop) with random actions over stairs with bumps: risers, noses, shanks and knees on edges.
TEST_CASE("Cholesky contact solve: recorded problems of a robot on stairs give the LU forces",
          "[sim]") {
  SimConfig config;
  config.contact.method.implicit_solve = "lu";
  const auto model = test::AnymalModel(config);
  const auto field = test::MakeField(61, 61, 0.1, [](double x, double y) {
    const double ring = std::floor(std::max(std::abs(x), std::abs(y)) / 0.3);
    return 0.15 * (10 - ring) + 0.03 * std::sin(7.0 * x) * std::cos(5.0 * y);
  });
  const TerrainSurface surface(field, model->config.contact, MaxContactRadius(*model));
  auto inst = BuildSimbodyInstance(*model, 0.0);
  StepScratch scratch = MakeStepScratch(*model);
  double worst_relative = 0.0;
  long problems = 0, max_points = 0, same_rounds = 0;
  for (int robot = 0; robot < 4; ++robot) {
    RobotData data = MakeRobotData(*model);
    Rng rng = MakeRng(11, "recorded-contact-problems", robot);
    InitialState s;
    s.p_GB_G = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), terrain::HeightAt(field, 0, 0) + 0.6);
    s.v_GB_G = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 0);
    SetInitialState(*model, s, data);
    std::vector<double> action(12);
    for (int step = 0; step < 60; ++step) {
      for (double& a : action) a = rng.Uniform(-2, 2);
      SetAction(*model, action.data(), data);
      for (int k = 0; k < model->config.decimation; ++k) {
        const int64_t solves_before = scratch.work.solves;
        StepRobot(*model, surface, *inst, scratch, data);
        if (data.num_touching_points == 0) continue;
        ContactVector F;
        const int n = SolveImplicitContactCholesky(scratch.problem, model->config.contact,
                                                   data.friction, model->config.dt_s, F);
        const double relative = MaxAbsDiff(F, scratch.F) / (1.0 + MaxAbs(scratch.F));
        worst_relative = std::max(worst_relative, relative);
        INFO("robot " << robot << " step " << step << " points " << data.num_touching_points);
        CHECK(relative <= 1e-6);
        same_rounds += n == scratch.work.solves - solves_before;
        max_points = std::max<long>(max_points, data.num_touching_points);
        ++problems;
      }
    }
  }
  WARN(problems << " recorded problems, up to " << max_points
                << " points: max |dF| / (1 + max |F|) " << worst_relative << ", same rounds in "
                << same_rounds);
  CHECK(problems > 500);
  CHECK(max_points >= 6);
  CHECK(same_rounds >= problems * 99 / 100);
}

// The Cholesky method builds M^-1 J^T from mtac's own mass matrix (physics_step.cc,
// CalcMassMatrix) and its Cholesky factor; the LU method from one Simbody M^-1 solve per column.
// From the same states, at random poses and with an added base mass, the operators agree.
TEST_CASE("the factorised mass matrix gives Simbody's M^-1 J^T and Delassus operator", "[sim]") {
  SimConfig lu_config, cholesky_config;
  lu_config.contact.method.implicit_solve = "lu";
  cholesky_config.contact.method.implicit_solve = "cholesky";
  const auto lu = test::AnymalModel(lu_config), cholesky = test::AnymalModel(cholesky_config);
  const auto field = test::FlatField();
  const TerrainSurface surface(field, lu->config.contact, MaxContactRadius(*lu));
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const double added_mass_kg = trial % 2 ? 3.0 : 0.0;
    auto inst_lu = BuildSimbodyInstance(*lu, added_mass_kg);
    auto inst_cholesky = BuildSimbodyInstance(*cholesky, added_mass_kg);
    StepScratch s_lu = MakeStepScratch(*lu), s_cholesky = MakeStepScratch(*cholesky);
    RobotData a = MakeRobotData(*lu), b = MakeRobotData(*cholesky);
    a.added_base_mass_kg = b.added_base_mass_kg = added_mass_kg;
    Rng rng = MakeRng(5, "mass-matrix-poses", trial);
    InitialState st;
    st.p_GB_G = Vec3(0, 0, 0.5);  // feet on or in the ground: contact at the first step
    const double roll = rng.Uniform(-0.3, 0.3), pitch = rng.Uniform(-0.3, 0.3);
    st.q_GB = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Vec3::UnitX()) *
                                 Eigen::AngleAxisd(pitch, Vec3::UnitY()));
    st.joint_pos_rad = lu->default_joint_pos_rad;
    for (double& q : st.joint_pos_rad) q += rng.Uniform(-0.4, 0.4);
    SetInitialState(*lu, st, a);
    SetInitialState(*cholesky, st, b);
    StepRobot(*lu, surface, *inst_lu, s_lu, a);
    StepRobot(*cholesky, surface, *inst_cholesky, s_cholesky, b);
    REQUIRE(a.delassus_age == 1);  // both refreshed at this step (then aged by it)
    REQUIRE(b.delassus_age == 1);
    REQUIRE(a.minv_jt.cols() == b.minv_jt.cols());
    REQUIRE(a.minv_jt.cols() > 0);
    const double scale = a.minv_jt.cwiseAbs().maxCoeff();
    worst = std::max(worst, (a.minv_jt - b.minv_jt).cwiseAbs().maxCoeff() / scale);
    CHECK((a.minv_jt - b.minv_jt).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK((a.delassus - b.delassus).cwiseAbs().maxCoeff() <=
          1e-9 * a.delassus.cwiseAbs().maxCoeff());
  }
  WARN("M^-1 J^T, factorised mass matrix against Simbody's M^-1: max relative difference "
       << worst);
}

}  // namespace
}  // namespace mtac::sim
