// The locomotion environment on flat ground: layout, a standing robot, time-outs and thread-count
// independence.

#include "env/locomotion_env.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "sim/robot_model.h"

using namespace mtac::env;

namespace {

std::shared_ptr<const mtac::sim::RobotModel> Model() {
  static const auto model = std::make_shared<const mtac::sim::RobotModel>(
      mtac::sim::LoadRobotModel(mtac::sim::SimConfig{}, MTAC_SOURCE_DIR));
  return model;
}

EnvConfig FlatConfig(int num_envs) {
  EnvConfig c;
  c.num_envs = num_envs;
  c.terrain.file = "plane";
  c.init_state.init_at_random_ep_len = false;
  c.domain_rand.push_robots = false;
  return c;
}

struct Buffers {
  std::vector<float> obs, rewards, actions;
  std::vector<uint8_t> dones, time_outs;
  StepOutput out;
  Buffers(const LocomotionEnv& env)
      : obs(env.num_envs() * env.observation_size()),
        rewards(env.num_envs()),
        actions(env.num_envs() * env.action_size(), 0.0f),
        dones(env.num_envs()),
        time_outs(env.num_envs()) {
    out = {obs, rewards, dones, time_outs};
  }
};

}  // namespace

TEST_CASE("A robot given zero actions stands on flat ground without terminating",
          "[env][locomotion]") {
  EnvConfig c = FlatConfig(2);
  c.init_state.base_velocity_range = 0.0;
  c.init_state.joint_pos_scale = {1.0, 1.0};
  LocomotionEnv env(c, Model(), nullptr, 1, 1);
  REQUIRE(env.observation_size() == 48);
  REQUIRE(env.action_size() == 12);
  Buffers b(env);
  for (int step = 0; step < 100; ++step) {
    env.Step(b.actions, b.out);
    REQUIRE(b.dones[0] == 0);
    REQUIRE(b.dones[1] == 0);
    for (float o : b.obs) REQUIRE(std::isfinite(o));
  }
  const auto& d = env.batch().data(0);
  // Standing: the sole is 0.549 m below the base at the default pose; PD (Kp 80) sags under load.
  CHECK(mtac::sim::p_GB_G(d).z() > 0.45);
  CHECK(mtac::sim::p_GB_G(d).z() < 0.56);
  // Projected gravity is (0, 0, -1) while standing level.
  CHECK(b.obs[8] == Approx(-1.0).margin(0.06));
  const EnvStatistics s = env.TakeStatistics();
  CHECK(s.num_steps == 200);
  CHECK(s.num_terminations == 0);
}

TEST_CASE("Episodes time out after ceil(episode_length_s / dt) + 1 steps, flagged as time-outs",
          "[env][locomotion]") {
  EnvConfig c = FlatConfig(1);
  c.episode_length_s = 0.2;  // 10 policy steps
  LocomotionEnv env(c, Model(), nullptr, 1, 1);
  Buffers b(env);
  for (int step = 1; step <= 10; ++step) {
    env.Step(b.actions, b.out);
    REQUIRE(b.dones[0] == 0);
  }
  env.Step(b.actions, b.out);
  CHECK(b.dones[0] == 1);
  CHECK(b.time_outs[0] == 1);
}

TEST_CASE("Results do not depend on the thread count", "[env][locomotion][determinism]") {
  EnvConfig c = FlatConfig(4);
  LocomotionEnv one(c, Model(), nullptr, 7, 1);
  LocomotionEnv two(c, Model(), nullptr, 7, 2);
  Buffers b1(one), b2(two);
  mtac::Rng rng(3);
  for (int step = 0; step < 30; ++step) {
    for (size_t k = 0; k < b1.actions.size(); ++k)
      b1.actions[k] = b2.actions[k] = static_cast<float>(rng.Uniform(-1, 1));
    one.Step(b1.actions, b1.out);
    two.Step(b2.actions, b2.out);
    REQUIRE(b1.obs == b2.obs);
    REQUIRE(b1.rewards == b2.rewards);
  }
}
