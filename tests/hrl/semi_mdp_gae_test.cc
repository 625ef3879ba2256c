// Semi-MDP GAE: the discount between decisions is gamma^tau, with the arithmetic in the test.

#include "hrl/semi_mdp_gae.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mtac::hrl;

TEST_CASE("Semi-MDP GAE discounts by gamma to the decision's duration", "[hrl][gae]") {
  // One robot, three decisions of 2, 5 and 1 control steps; gamma 0.9 per step, lambda 0.5.
  const float rewards[] = {1.0f, 2.0f, -1.0f};
  const int32_t durations[] = {2, 5, 1};
  const uint8_t dones[] = {0, 0, 0};
  const float values[] = {0.5f, 1.0f, 0.25f};
  const float last_values[] = {2.0f};
  SemiMdpGaeInputs in;
  in.num_decisions = 3;
  in.num_envs = 1;
  in.rewards = rewards;
  in.durations = durations;
  in.dones = dones;
  in.values = values;
  in.last_values = last_values;
  in.gamma = 0.9;
  in.lam = 0.5;
  float adv[3], ret[3];
  ComputeSemiMdpGae(in, adv, ret);
  const double g2 = 0.81, g5 = std::pow(0.9, 5), g1 = 0.9;
  const double d2 = -1.0 + g1 * 2.0 - 0.25;
  const double d1 = 2.0 + g5 * 0.25 - 1.0;
  const double d0 = 1.0 + g2 * 1.0 - 0.5;
  const double a2 = d2, a1 = d1 + g5 * 0.5 * a2, a0 = d0 + g2 * 0.5 * a1;
  CHECK(adv[2] == Approx(a2));
  CHECK(adv[1] == Approx(a1));
  CHECK(adv[0] == Approx(a0));
  CHECK(ret[0] == Approx(a0 + 0.5));
  // With tau = 1 everywhere it is ordinary GAE with the per-step gamma.
  const int32_t ones[] = {1, 1, 1};
  in.durations = ones;
  ComputeSemiMdpGae(in, adv, ret);
  const double e2 = -1.0 + 0.9 * 2.0 - 0.25, e1 = 2.0 + 0.9 * 0.25 - 1.0 + 0.45 * e2;
  CHECK(adv[1] == Approx(e1));
}

TEST_CASE("An episode end stops bootstrapping and advantage flow", "[hrl][gae]") {
  // Two robots, two decisions, row k * 2 + i; robot 0's first decision ended its episode.
  const float rewards[] = {3.0f, 1.0f, 4.0f, 1.0f};
  const int32_t durations[] = {10, 10, 10, 10};
  const uint8_t dones[] = {1, 0, 0, 1};
  const float values[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const float last_values[] = {5.0f, 5.0f};
  SemiMdpGaeInputs in;
  in.num_decisions = 2;
  in.num_envs = 2;
  in.rewards = rewards;
  in.durations = durations;
  in.dones = dones;
  in.values = values;
  in.last_values = last_values;
  in.gamma = 0.99;
  in.lam = 0.95;
  float adv[4], ret[4];
  ComputeSemiMdpGae(in, adv, ret);
  const double g = std::pow(0.99, 10);
  CHECK(adv[0] == Approx(3.0 - 1.0));  // done: no V(s') and no later advantage
  CHECK(adv[2] == Approx(4.0 + g * 5.0 - 1.0));
  CHECK(adv[3] == Approx(1.0 - 1.0));  // robot 1's last decision ended: last value unused
  CHECK(adv[1] == Approx(1.0 + g * 1.0 - 1.0 + g * 0.95 * adv[3]));
}
