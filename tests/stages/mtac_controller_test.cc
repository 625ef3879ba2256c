// The MTAC controller (Algorithm 1) over tiny experts: decision hold and re-decision, inactive
// robots, blend against argmax, the high-level observation and its history, and the time-out
// bootstrap of a cut decision.

#include <catch2/catch.hpp>

#include "train_high_fixtures.h"

using namespace mtac::stages::fixtures;
using namespace mtac::stages;
using namespace mtac::policy;
using namespace mtac::hrl;

TEST_CASE("The controller holds the chosen expert for exactly d control steps, then re-decides",
          "[stages][train_high][controller]") {
  auto experts = std::make_shared<const ExpertSet>(LoadExperts({Experts().a, Experts().b}));
  PlaneEnv plane(*experts, 2);
  mtac::hrl::ControllerConfig config;  // argmax
  config.d_min_s = 0.1;                // 5 control steps of 20 ms, no duration output
  config.d_max_s = 0.1;
  MtacController controller(experts, config, 2, 0.02);
  REQUIRE(controller.high_action_size() == 2);
  REQUIRE(controller.high_observation_size() == 36);
  std::vector<float> obs(2 * 48), actions(2 * 12), rewards(2), expected(12);
  std::vector<uint8_t> dones(2), time_outs(2);
  PolicyInference a(*experts->policies[0].model, 1), b(*experts->policies[1].model, 1);
  int decisions = 0;
  for (int t = 0; t < 12; ++t) {
    plane.env->GetObservations(obs);
    const std::vector<int> due = controller.FindDueRobots(*plane.env, obs);
    // Decisions at steps 0, 5 and 10 only, for both robots.
    CHECK(due.size() == (t % 5 == 0 ? 2u : 0u));
    if (!due.empty()) {
      ++decisions;
      const float prefer_b[] = {0.2f, 0.9f}, prefer_a[] = {0.9f, 0.2f};
      controller.Decide(0, prefer_b);
      controller.Decide(1, prefer_a);
      CHECK(controller.decision(0).expert == 1);
      CHECK(controller.decision(1).expert == 0);
    }
    controller.ComputeActions(*plane.env, obs, actions);
    // argmax: robot 0's joint actions are expert b's, robot 1's expert a's, exactly.
    b.Act(obs.data(), 1, expected.data());
    CHECK(std::vector<float>(actions.begin(), actions.begin() + 12) == expected);
    a.Act(obs.data() + 48, 1, expected.data());
    CHECK(std::vector<float>(actions.begin() + 12, actions.end()) == expected);
    CHECK(controller.clock(0).remaining_steps() == 4 - t % 5);
    plane.env->Step(actions, {obs, rewards, dones, time_outs});
  }
  CHECK(decisions == 3);
}

TEST_CASE("An inactive robot is skipped: no decision, no expert run, its action row untouched",
          "[stages][train_high][controller]") {
  auto experts = std::make_shared<const ExpertSet>(LoadExperts({Experts().a, Experts().b}));
  PlaneEnv plane(*experts, 3);
  MtacController controller(experts, mtac::hrl::ControllerConfig{}, 3, 0.02);
  std::vector<float> obs(3 * 48), actions(3 * 12, 7.0f), expected(12);
  plane.env->SetActive(1, false);
  plane.env->GetObservations(obs);
  REQUIRE(controller.FindDueRobots(*plane.env, obs) == std::vector<int>{0, 2});
  const float prefer_b[] = {0.2f, 0.9f, 0.0f};
  controller.Decide(0, prefer_b);
  controller.Decide(2, prefer_b);
  controller.ComputeActions(*plane.env, obs, actions);
  for (int k = 12; k < 24; ++k) REQUIRE(actions[k] == 7.0f);
  CHECK(controller.clock(1).due());
  // Robots 0 and 2 got expert b's actions, exactly, though expert b ran on two rows only.
  PolicyInference b(*experts->policies[1].model, 1);
  for (int i : {0, 2}) {
    b.Act(obs.data() + i * 48, 1, expected.data());
    CHECK(std::vector<float>(actions.begin() + i * 12, actions.begin() + (i + 1) * 12) == expected);
  }
}

TEST_CASE("blend with one-hot weights equals that expert", "[stages][train_high][controller]") {
  auto experts = std::make_shared<const ExpertSet>(LoadExperts({Experts().a, Experts().b}));
  PlaneEnv plane(*experts, 1);
  mtac::hrl::ControllerConfig config;
  config.selector = "blend";
  MtacController controller(experts, config, 1, 0.02);
  std::vector<float> obs(48), actions(12), expected(12);
  plane.env->GetObservations(obs);
  REQUIRE(controller.FindDueRobots(*plane.env, obs).size() == 1);
  const float one_hot_b[] = {-100.0f, 100.0f, 0.0f};  // softmax weights exactly (0, 1)
  controller.Decide(0, one_hot_b);
  CHECK(controller.decision(0).weights == std::vector<float>{0.0f, 1.0f});
  controller.ComputeActions(*plane.env, obs, actions);
  PolicyInference(*experts->policies[1].model, 1).Act(obs.data(), 1, expected.data());
  CHECK(actions == expected);
}

TEST_CASE("The high-level observation of any moment is the one a decision there would see",
          "[stages][train_high][controller]") {
  // train-high bootstraps a decision cut by the time limit with the critic's value of this
  // observation at the cut.
  auto experts = std::make_shared<const ExpertSet>(LoadExperts({Experts().a, Experts().b}));
  PlaneEnv plane(*experts, 2);
  mtac::hrl::ControllerConfig config;
  config.observation = "compact_15";  // 12 base values, then the previous expert's one-hot
  MtacController controller(experts, config, 2, 0.02);
  REQUIRE(controller.high_observation_size() == 14);
  std::vector<float> obs(2 * 48), now(14);
  plane.env->GetObservations(obs);
  REQUIRE(controller.FindDueRobots(*plane.env, obs).size() == 2);
  for (int i = 0; i < 2; ++i) {
    controller.BuildHighObservation(*plane.env, obs, i, now);
    const auto due_obs = controller.high_observation(i);
    CHECK(now == std::vector<float>(due_obs.begin(), due_obs.end()));
    CHECK(now[12] == 0.0f);  // no previous expert at an episode start
    CHECK(now[13] == 0.0f);
  }
  const float prefer_b[] = {0.2f, 0.9f, 0.0f};  // confidences, then the duration output
  controller.Decide(1, prefer_b);
  controller.BuildHighObservation(*plane.env, obs, 1, now);  // robot 1, after choosing b
  CHECK(now[12] == 0.0f);
  CHECK(now[13] == 1.0f);
  const auto robot_1 = std::span<const float>(obs).subspan(48, 12);
  CHECK(std::vector<float>(now.begin(), now.begin() + 12) ==
        std::vector<float>(robot_1.begin(), robot_1.end()));
}

TEST_CASE("A decision cut by the time limit is bootstrapped with the value where it was cut",
          "[stages][train_high][bootstrap]") {
  // Run A: every robot's first decision holds 4 tau steps but the episode ends after tau steps.
  // Run B: the same start with decisions of tau steps and a long episode, so B's first decision
  // covers the same tau steps and its second one is taken in the state where A was cut. Then
  // R_A = R_B,1 + gamma^tau V_B,2, with V_B,2 the critic's value of that decision's observation.
  mtac::testing::TempDir dir("train_high_bootstrap");
  const auto& e = Experts();
  const auto& sim = LoadExperts({e.a, e.b}).low_level_config().sim;
  const double dt_s = sim.dt_s * sim.decimation;
  const int tau = 5;
  auto config = [&](double d_s, double episode_s, int decisions) {
    TrainHighConfig c = TinyHigh({e.a, e.b}, 1);
    c.controller.d_min_s = d_s;  // a fixed duration: no duration output, same action size
    c.controller.d_max_s = d_s;
    c.episodes.episode_length_s = episode_s;
    c.episodes.goal_distance_m = 100.0;
    c.ppo.num_steps_per_env = decisions;
    return c;
  };
  struct Seen {
    std::vector<float> rewards, values;
    std::vector<uint8_t> dones;
  };
  auto collect = [&](const TrainHighConfig& c, const std::string& name) {
    Seen seen;
    TrainHighOptions o;
    o.out = dir / name;
    o.quiet = true;
    o.num_threads = 1;
    o.on_rollout = [&](const mtac::rl::RolloutStorage& s) {
      seen.rewards = s.rewards;
      seen.values = s.values;
      seen.dones = s.dones;
    };
    RunTrainHigh(c, mtac::config::ToYaml(c), o);
    return seen;
  };
  const TrainHighConfig config_a = config(4 * tau * dt_s, tau * dt_s, 1);
  const Seen a = collect(config_a, "a.h5");
  const Seen b = collect(config(tau * dt_s, 6.0, 2), "b.h5");
  const int n = 4;
  REQUIRE(a.rewards.size() == static_cast<size_t>(n));
  REQUIRE(b.rewards.size() == static_cast<size_t>(2 * n));
  const double discount = std::pow(config_a.ppo.gamma, tau);
  for (int i = 0; i < n; ++i) {
    INFO("robot " << i);
    REQUIRE(b.dones[i] == 0);           // B's first decision ended by its duration, not by a fall
    CHECK(a.dones[i] == 1);             // A's was cut and counts as done
    CHECK(a.values[i] == b.values[i]);  // the same start, the same critic
    CHECK(a.rewards[i] ==
          Approx(b.rewards[i] + discount * b.values[n + i]).epsilon(1e-5).margin(1e-6));
    // Not the value at the decision's start (the bootstrap of train-high stage version 1).
    CHECK(a.rewards[i] != Approx(b.rewards[i] + discount * b.values[i]).epsilon(1e-5).margin(1e-6));
  }
}

TEST_CASE("Missing or incompatible experts fail before training starts",
          "[stages][train_high][errors]") {
  mtac::testing::TempDir dir("train_high_errors");
  const auto out = dir / "high.h5";
  const auto& e = Experts();
  CHECK_THROWS_WITH(TrainHigh(TinyHigh({e.a, dir / "missing.h5"}, 1), out, false),
                    Catch::Contains("missing.h5") && Catch::Contains("not found"));
  CHECK_THROWS_WITH(TrainHigh(TinyHigh({e.a, e.wide}, 1), out, false),
                    Catch::Contains(e.wide.string()) && Catch::Contains("observation size 235"));
  CHECK_THROWS_WITH(
      TrainHigh(TinyHigh({e.a, e.other_sim}, 1), out, false),
      Catch::Contains(e.other_sim.string()) && Catch::Contains("different robot or simulator"));
  CHECK_THROWS_WITH(LoadExperts({e.a}), Catch::Contains("at least two"));
  CHECK(!std::filesystem::exists(out));
  CHECK(!std::filesystem::exists(dir / "high.h5.tmp"));
}

TEST_CASE("The history observation shows the joint rows of 5 and 10 control steps ago",
          "[stages][train_high][controller]") {
  auto experts = std::make_shared<const ExpertSet>(LoadExperts({Experts().a, Experts().b}));
  PlaneEnv plane(*experts, 1);
  mtac::hrl::ControllerConfig config;
  config.observation = "paper_history";
  config.history.duration_s = 0.2;
  config.history.interval_s = 0.1;         // 5 control steps of 20 ms
  config.d_min_s = config.d_max_s = 0.02;  // a decision every step
  MtacController controller(experts, config, 1, 0.02);
  REQUIRE(controller.high_observation_size() == 36 + 2 * 24);
  std::vector<float> obs(48), actions(12), rewards(1), now(84);
  std::vector<uint8_t> dones(1), time_outs(1);
  std::vector<std::vector<float>> joint_rows;  // the joint part (values 12..35) of each step
  const float choose_a[] = {0.9f, 0.1f};
  for (int t = 0; t < 14; ++t) {
    plane.env->GetObservations(obs);
    joint_rows.emplace_back(obs.begin() + 12, obs.begin() + 36);
    REQUIRE(controller.FindDueRobots(*plane.env, obs).size() == 1);
    controller.BuildHighObservation(*plane.env, obs, 0, now);
    for (int m = 1; m <= 2; ++m) {
      // m x 5 steps ago, or the oldest row this episode (at t = 0: the current one).
      const auto& expected = joint_rows[std::max(0, t - 5 * m)];
      CHECK(std::vector<float>(now.begin() + 36 + 24 * (m - 1), now.begin() + 36 + 24 * m) ==
            expected);
    }
    controller.Decide(0, choose_a);
    controller.ComputeActions(*plane.env, obs, actions);
    plane.env->Step(actions, {obs, rewards, dones, time_outs});
  }
  // Saved and loaded, the history gives the same observation; a new episode starts it again.
  MtacController copy(experts, config, 1, 0.02);
  copy.LoadHistory(controller.SaveHistory());
  std::vector<float> again(84);
  plane.env->GetObservations(obs);
  controller.BuildHighObservation(*plane.env, obs, 0, now);
  copy.BuildHighObservation(*plane.env, obs, 0, again);
  CHECK(now == again);
  controller.ResetRobot(0);
  controller.BuildHighObservation(*plane.env, obs, 0, now);
  CHECK(std::vector<float>(now.begin() + 36, now.begin() + 60) ==
        std::vector<float>(obs.begin() + 12, obs.begin() + 36));
  CHECK_THROWS_WITH(copy.LoadHistory(std::vector<float>(3)),
                    Catch::StartsWith("MtacController: saved history has 3 values"));
}
