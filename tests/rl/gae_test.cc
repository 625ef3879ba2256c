// GAE and returns on a hand-computed three-step rollout (rsl_rl's compute_returns), with a
// time-out, a termination and a bootstrap from the last value.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "rl/gae.h"

namespace mtac::rl {
namespace {

TEST_CASE("GAE on a three-step rollout with a time-out and a termination", "[gae]") {
  const double gamma = 0.9, lam = 0.8;
  // Two environments, step-major (index t * 2 + i).
  // env 0: times out at step 1 and terminates at step 2; env 1: never done.
  std::vector<float> rewards = {1, 0, 2, 0, 3, 1};
  const std::vector<uint8_t> dones = {0, 0, 1, 0, 1, 0};
  const std::vector<uint8_t> time_outs_step1 = {1, 0};
  const std::vector<float> values = {0.5f, 1, 1, 1, 2, 1};
  const std::vector<float> last_values = {4, 2};

  // Time-out bootstrapping at step 1: r += gamma V(s_1) for env 0 only.
  AddTimeOutBootstrap(2, time_outs_step1.data(), values.data() + 2, gamma, rewards.data() + 2);
  CHECK(rewards[2] == Approx(2 + 0.9 * 1.0));
  CHECK(rewards[3] == 0.0f);

  std::vector<float> advantages(6), returns(6);
  ComputeGae({3, 2, rewards.data(), dones.data(), values.data(), last_values.data(), gamma, lam},
             advantages.data(), returns.data());

  // env 0, backwards: the termination at t = 2 cuts V_3, the time-out at t = 1 cuts V_2.
  const double a2 = 3 - 2.0;    // delta_2 = r_2 - V_2
  const double a1 = 2.9 - 1.0;  // delta_1 = r_1 (bootstrapped) - V_1
  const double a0 = (1 + gamma * 1.0 - 0.5) + gamma * lam * a1;
  CHECK(advantages[4] == Approx(a2));
  CHECK(advantages[2] == Approx(a1));
  CHECK(advantages[0] == Approx(a0));
  CHECK(a0 == Approx(2.768));
  CHECK(returns[4] == Approx(a2 + 2.0));
  CHECK(returns[2] == Approx(a1 + 1.0));
  CHECK(returns[0] == Approx(a0 + 0.5));

  // env 1: bootstrapped from last_values at the end.
  const double b2 = 1 + gamma * 2 - 1;
  const double b1 = (0 + gamma * 1 - 1) + gamma * lam * b2;
  const double b0 = (0 + gamma * 1 - 1) + gamma * lam * b1;
  CHECK(advantages[5] == Approx(b2));
  CHECK(advantages[3] == Approx(b1));
  CHECK(advantages[1] == Approx(b0));
  CHECK(b0 == Approx(0.76112));
  CHECK(returns[1] == Approx(b0 + 1));
}

TEST_CASE("Advantage normalisation uses the unbiased std", "[gae]") {
  std::vector<float> a = {1, 2, 3, 4};
  NormalizeAdvantages(a.data(), 4);
  const double std = std::sqrt(5.0 / 3.0);
  CHECK(a[0] == Approx(-1.5 / std));
  CHECK(a[3] == Approx(1.5 / std));
  CHECK(a[1] + a[2] == Approx(0.0).margin(1e-6));
}

}  // namespace
}  // namespace mtac::rl
