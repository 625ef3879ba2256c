// The point-mass task: dynamics and reward by hand, termination versus time-out, auto-reset.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "rl/tasks/point_mass_env.h"

namespace mtac::rl {
namespace {

struct Buffers {
  explicit Buffers(int n) : obs(n * 4), rewards(n), dones(n), time_outs(n) {}
  env::StepOutput out() { return {obs, rewards, dones, time_outs}; }
  std::vector<float> obs, rewards;
  std::vector<uint8_t> dones, time_outs;
};

TEST_CASE("Point mass: one step by hand", "[point_mass]") {
  PointMassEnv env(1, 4);
  Buffers b(1);
  env.GetObservations(b.obs);
  const double dx = b.obs[0], dy = b.obs[1];  // goal - position
  CHECK(b.obs[2] == 0.0f);
  const std::vector<float> action = {2.0f, -0.5f};  // x clipped to 1
  env.Step(action, b.out());
  const double vx = 0.1 * 4.0 * 1.0, vy = 0.1 * 4.0 * -0.5;
  CHECK(b.obs[2] == Approx(vx));
  CHECK(b.obs[3] == Approx(vy));
  CHECK(b.obs[0] == Approx(dx - 0.1 * vx).margin(1e-6));
  CHECK(b.obs[1] == Approx(dy - 0.1 * vy).margin(1e-6));
  const double distance = std::hypot(dx - 0.1 * vx, dy - 0.1 * vy);
  CHECK(b.rewards[0] == Approx(1 - std::tanh(distance) - 0.01 * (1 + 0.25)).margin(1e-6));
  CHECK(b.dones[0] == 0);
}

TEST_CASE("Point mass: time-out after the episode length, termination outside the arena",
          "[point_mass]") {
  Buffers b(2);
  PointMassEnv env(2, 8);
  // env 0 stands still; env 1 pushes right at full force until it leaves the arena.
  const std::vector<float> actions = {0, 0, 1, 0};
  int terminated_at = -1;
  for (int t = 1; t <= PointMassEnv::kEpisodeLength; ++t) {
    env.Step(actions, b.out());
    if (t < PointMassEnv::kEpisodeLength) REQUIRE(b.dones[0] == 0);
    if (b.dones[1] && terminated_at < 0) {
      terminated_at = t;
      CHECK(b.time_outs[1] == 0);
      CHECK(b.obs[4 + 2] == 0.0f);  // reset: velocity zero again
    }
  }
  CHECK(b.dones[0] == 1);
  CHECK(b.time_outs[0] == 1);
  CHECK(b.obs[2] == 0.0f);
  CHECK(terminated_at > 0);
  CHECK(terminated_at < PointMassEnv::kEpisodeLength);
}

}  // namespace
}  // namespace mtac::rl
