// Bit-identical trajectories for any thread count; Reset restores the exact initial state.
#include <catch2/catch.hpp>

#include "core/rng.h"
#include "sim/initial_state.h"
#include "sim_test_util.h"

namespace mtac::sim {
namespace {

terrain::Heightfield Bumpy() {
  return test::MakeField(
      61, 61, 0.1, [](double x, double y) { return 0.03 * std::sin(7.0 * x) * std::cos(5.0 * y); });
}

// A stair pyramid (0.15 m steps, 0.3 m treads) over the bumps: risers are walls of the trimesh.
terrain::Heightfield Stairs() {
  return test::MakeField(61, 61, 0.1, [](double x, double y) {
    const double ring = std::floor(std::max(std::abs(x), std::abs(y)) / 0.3);
    return 0.15 * (10 - ring) + 0.03 * std::sin(7.0 * x) * std::cos(5.0 * y);
  });
}

// Runs 6 robots with per-robot random actions, frictions and masses; returns all q and u.
// `inactive_at[i]` >= 0: robot i is made inactive before that step (never, when -1).
// `config`: the contact method (default: capsules as capsules, the Cholesky solve).
std::vector<double> Run(int threads, const terrain::Heightfield& field,
                        const std::vector<int>& inactive_at = std::vector<int>(6, -1),
                        const SimConfig& config = {}) {
  const auto model = test::AnymalModel(config);
  RobotBatch batch(model, &field, 6, threads);
  for (int i = 0; i < 6; ++i) {
    Rng rng = MakeRng(7, "sim-determinism", i);
    batch.SetFriction(i, rng.Uniform(0.5, 1.25));
    batch.SetAddedBaseMass(i, rng.Uniform(-5, 5));
    InitialState s;
    s.p_GB_G = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), terrain::HeightAt(field, 0, 0) + 0.6);
    s.v_GB_G = Vec3(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), 0);
    batch.SetInitialState(i, s);
  }
  std::vector<double> action(12);
  for (int step = 0; step < 25; ++step) {
    for (int i = 0; i < 6; ++i)
      if (inactive_at[i] == step) batch.SetActive(i, false);
    for (int i = 0; i < 6; ++i) {
      Rng rng = MakeRng(7, "sim-actions", step * 6 + i);
      for (double& a : action) a = rng.Uniform(-1, 1);
      batch.SetAction(i, action.data());
    }
    batch.Step();
  }
  std::vector<double> out;
  for (int i = 0; i < 6; ++i) {
    out.insert(out.end(), batch.data(i).q.begin(), batch.data(i).q.end());
    out.insert(out.end(), batch.data(i).u.begin(), batch.data(i).u.end());
  }
  return out;
}

TEST_CASE("1 and 2 threads give bit-identical trajectories", "[sim]") {
  SimConfig legacy;
  legacy.contact.method = ContactMethodConfig::Legacy();
  for (const SimConfig& config : {SimConfig{}, legacy}) {
    INFO("capsules " << config.contact.method.capsules << ", solve "
                     << config.contact.method.implicit_solve);
    for (const auto& field : {Bumpy(), Stairs()}) {
      const std::vector<int> always(6, -1);
      const std::vector<double> one = Run(1, field, always, config),
                                two = Run(2, field, always, config);
      REQUIRE(one.size() == two.size());
      for (size_t k = 0; k < one.size(); ++k) REQUIRE(one[k] == two[k]);
      for (double v : one) REQUIRE(std::isfinite(v));
    }
  }
}

TEST_CASE("inactive robots stay frozen; the others run as in a full batch on any thread count",
          "[sim]") {
  const auto field = Stairs();
  const std::vector<double> full = Run(1, field);
  // Robots 0, 1 and 2 (all of worker 0's chunk with 2 threads) stop early; 5 stops late.
  const std::vector<int> stops = {3, 0, 10, -1, -1, 20};
  const std::vector<double> one = Run(1, field, stops), three = Run(3, field, stops);
  REQUIRE(one == three);
  const size_t per_robot = full.size() / 6;
  for (int i : {3, 4})  // never stopped: the same trajectory as in the full batch
    for (size_t k = 0; k < per_robot; ++k)
      REQUIRE(one[i * per_robot + k] == full[i * per_robot + k]);
  // A robot stopped at step s holds the state it had after s steps: rerun with that many steps.
  const std::vector<double> never = Run(1, field, std::vector<int>(6, 0));
  const size_t q_and_u = per_robot;
  for (size_t k = 0; k < q_and_u; ++k) CHECK(one[1 * per_robot + k] == never[1 * per_robot + k]);
  CHECK(one[0] != full[0]);  // robot 0 stopped after 3 of 25 steps
}

TEST_CASE("reset restores the exact initial state and replays identically", "[sim]") {
  const auto model = test::AnymalModel();
  const auto field = Bumpy();
  RobotBatch batch(model, &field, 1, 1);
  InitialState s;
  s.p_GB_G = Vec3(0.1, 0.2, 0.58);
  s.joint_pos_rad = {0.1, 0.5, -0.9, -0.1, -0.5, 0.9, 0.1, 0.5, -0.9, -0.1, -0.5, 0.9};
  batch.SetInitialState(0, s);
  const std::vector<double> q0 = batch.data(0).q, u0 = batch.data(0).u;
  const std::vector<double> action = {0.3, -0.2, 0.1,  0.0, 0.4, -0.4,
                                      0.2, 0.2,  -0.1, 0.1, 0.0, 0.3};
  auto run = [&] {
    batch.SetAction(0, action.data());
    for (int k = 0; k < 20; ++k) batch.Step();
    return std::make_pair(batch.data(0).q, batch.data(0).u);
  };
  const auto first = run();
  CHECK(first.first != q0);
  batch.Reset(0);
  CHECK(batch.data(0).q == q0);
  CHECK(batch.data(0).u == u0);
  CHECK(batch.data(0).time_s == 0.0);
  const auto second = run();
  CHECK(second.first == first.first);
  CHECK(second.second == first.second);
}

}  // namespace
}  // namespace mtac::sim

namespace mtac::sim {
namespace {

TEST_CASE("randomised initial states follow the previous work's ranges", "[sim]") {
  const auto model = test::AnymalModel();
  Rng rng = MakeRng(3, "sim-initial-state");
  for (int k = 0; k < 50; ++k) {
    const InitialState s = SampleInitialState(*model, Vec3(4, 5, 0.2), rng);
    CHECK(std::abs(s.p_GB_G.x() - 4) <= 1.0);
    CHECK(s.p_GB_G.z() == Approx(0.8));
    CHECK(s.joint_pos_rad[0] == 0.0);  // HAA default 0 stays 0
    CHECK(s.joint_pos_rad[1] >= 0.2);  // LF_HFE 0.4 x [0.5, 1.5]
    CHECK(s.joint_pos_rad[1] <= 0.6);
    CHECK(s.v_GB_G.cwiseAbs().maxCoeff() <= 0.5);
    CHECK(s.w_GB_G.cwiseAbs().maxCoeff() <= 0.5);
  }
}

}  // namespace
}  // namespace mtac::sim
