// The MTAC controller and train-high: the hold of a decision for exactly d control steps, argmax
// and blend against the experts' own actions, clear errors for missing or incompatible experts,
// resume equal to an uninterrupted run bit for bit, play with a high-level policy, and on a smoke
// setting (a walking expert against a barely trained one on flat ground) a selector that learns to
// prefer the walker; a decision cut by the time limit bootstrapped with the value at the cut.

#include "stages/train_high_stage.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "env/evaluation_config.h"
#include "hrl/expert_set.h"
#include "hrl/high_policy_file.h"
#include "hrl/load_policy_driver.h"
#include "hrl/mtac_controller.h"
#include "policy/policy_driver.h"
#include "policy/policy_file.h"
#include "policy/policy_inference.h"
#include "rl/rollout_storage.h"
#include "sim/robot_model.h"
#include "stages/play_stage.h"
#include "stages/train_expert_stage.h"
#include "test_util.h"

using namespace mtac::stages;
using namespace mtac::policy;
using namespace mtac::hrl;

namespace {

TrainExpertConfig TinyExpert(const std::string& name, uint64_t seed) {
  TrainExpertConfig c = mtac::config::LoadFromText<TrainExpertConfig>(R"(
seed: 3
sim: {urdf: )" + std::string(MTAC_SOURCE_DIR) + R"(/configs/robots/anymal_c.urdf}
env:
  num_envs: 4
  episode_length_s: 0.3
  terrain: {file: plane, curriculum: false}
ppo:
  num_steps_per_env: 4
  num_mini_batches: 2
  actor_hidden_dims: [16]
  critic_hidden_dims: [16]
train: {max_iterations: 1, save_interval: 1}
)",
                                                                      "tiny_expert.yaml");
  c.name = name;
  c.seed = seed;
  return c;
}

std::filesystem::path Train(const TrainExpertConfig& c, const std::filesystem::path& out) {
  TrainExpertOptions o;
  o.out = out;
  o.quiet = true;
  RunTrainExpert(c, mtac::config::ToYaml(c), o);
  return out;
}

// Tiny experts written once per test run.
struct TinyExperts {
  mtac::testing::TempDir dir{"train_high_experts"};
  std::filesystem::path a, b, wide, other_sim;
  TinyExperts() {
    a = Train(TinyExpert("a", 3), dir / "a.h5");
    b = Train(TinyExpert("b", 4), dir / "b.h5");
    TrainExpertConfig wide_config = TinyExpert("wide", 5);
    wide_config.env.observations.measure_heights = true;  // 48 + 187 observations
    wide = Train(wide_config, dir / "wide.h5");
    TrainExpertConfig other = TinyExpert("other", 6);
    other.sim.dt_s = 0.004;  // another simulator setting
    other.sim.decimation = 5;
    other_sim = Train(other, dir / "other_sim.h5");
  }
};

const TinyExperts& Experts() {
  static const TinyExperts experts;
  return experts;
}

TrainHighConfig TinyHigh(const std::vector<std::filesystem::path>& experts, int iterations) {
  std::string list;
  for (const auto& e : experts) list += (list.empty() ? "" : ", ") + e.string();
  TrainHighConfig c = mtac::config::LoadFromText<TrainHighConfig>("experts: [" + list + "]" + R"(
seed: 7
controller: {d_min_s: 0.04, d_max_s: 0.12}
episodes:
  episode_length_s: 0.5
  goal_distance_m: 0.5
  terrain_files: [plane]
  num_envs_per_terrain: 4
ppo:
  num_steps_per_env: 3
  num_mini_batches: 2
  actor_hidden_dims: [8]
  critic_hidden_dims: [8]
train: {save_interval: 1}
)",
                                                                  "tiny_high.yaml");
  c.train.max_iterations = iterations;
  return c;
}

TrainHighSummary TrainHigh(const TrainHighConfig& c, const std::filesystem::path& out, bool resume,
                           int threads = 2) {
  TrainHighOptions o;
  o.out = out;
  o.resume = resume;
  o.quiet = true;
  o.num_threads = threads;
  return RunTrainHigh(c, mtac::config::ToYaml(c), o);
}

template <class T>
std::vector<T> Read(const std::filesystem::path& path, const std::string& name) {
  return mtac::h5::Reader(path).ReadArray<T>(name).data;
}

// A plane environment for the experts' observation layout.
struct PlaneEnv {
  std::shared_ptr<const mtac::sim::RobotModel> model;
  std::unique_ptr<mtac::env::LocomotionEnv> env;
  PlaneEnv(const ExpertSet& experts, int n) {
    model = std::make_shared<const mtac::sim::RobotModel>(
        mtac::sim::LoadRobotModel(experts.low_level_config().sim));
    env = std::make_unique<mtac::env::LocomotionEnv>(
        mtac::env::EvaluationEnvConfig(experts.low_level_config().env, n, 5.0, "plane"), model,
        nullptr, 1, 1);
    env->Reset();
  }
};

}  // namespace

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

TEST_CASE("train-high resumed after k iterations equals the uninterrupted run bit for bit",
          "[stages][train_high][resume]") {
  mtac::testing::TempDir dir("train_high_resume");
  const auto& e = Experts();
  const auto straight = dir / "straight.h5";
  const auto resumed = dir / "resumed.h5";
  TrainHigh(TinyHigh({e.a, e.b}, 3), straight, false, /*threads=*/1);
  TrainHigh(TinyHigh({e.a, e.b}, 2), resumed, false, /*threads=*/2);
  const TrainHighSummary s = TrainHigh(TinyHigh({e.a, e.b}, 3), resumed, true, /*threads=*/2);
  CHECK(s.iterations_done == 3);
  {  // with the history observation, whose rows are part of the checkpoint
    auto history = [&](int iterations) {
      TrainHighConfig c = TinyHigh({e.a, e.b}, iterations);
      c.controller.observation = "paper_history";
      return c;
    };
    const auto straight_history = dir / "straight_history.h5";
    const auto resumed_history = dir / "resumed_history.h5";
    TrainHigh(history(3), straight_history, false, /*threads=*/1);
    TrainHigh(history(2), resumed_history, false, /*threads=*/1);
    TrainHigh(history(3), resumed_history, true, /*threads=*/1);
    for (const char* name : {"/actor/layer_0/weight", "/critic/layer_0/weight"})
      CHECK(Read<float>(straight_history, name) == Read<float>(resumed_history, name));
    CHECK(Read<double>(straight_history, "/log/mean_return") ==
          Read<double>(resumed_history, "/log/mean_return"));
  }
  for (const char* name : {"/actor/layer_0/weight", "/actor/layer_1/bias", "/critic/layer_0/weight",
                           "/policy/std", "/optimizer/exp_avg/actor/layer_0/weight"})
    CHECK(Read<float>(straight, name) == Read<float>(resumed, name));
  for (const char* name :
       {"/log/mean_return", "/log/expert_share_a", "/log/mean_duration_s", "/log/episodes"})
    CHECK(Read<double>(straight, name) == Read<double>(resumed, name));
  CHECK(Read<double>(straight, "/log/iteration") == std::vector<double>{1, 2, 3});
  // Another config cannot resume.
  TrainHighConfig other = TinyHigh({e.a, e.b}, 4);
  other.reward.fall = 1.0;
  CHECK_THROWS_WITH(TrainHigh(other, resumed, true), Catch::Contains("cannot resume"));
  // The artifact: schema, expert files as provenance inputs with their hashes.
  const auto p = mtac::ReadProvenance(mtac::h5::Reader(straight));
  CHECK(p.schema == "mtac.high_policy");
  CHECK(p.stage == "train-high");
  REQUIRE(p.input_paths.size() == 2);
  CHECK(p.input_paths[0] == e.a.string());
  CHECK(p.input_sha256[1].size() == 64);
  CHECK(std::filesystem::exists(dir / "straight_log.csv"));
}

TEST_CASE("A high-level policy drives evaluate and play through PolicyDriver",
          "[stages][train_high][driver]") {
  mtac::testing::TempDir dir("train_high_driver");
  const auto& e = Experts();
  const auto high = dir / "high.h5";
  TrainHigh(TinyHigh({e.a, e.b}, 1), high, false);
  auto driver = LoadPolicyDriver(high, 3);
  CHECK(driver->expert_names() == std::vector<std::string>{"a", "b"});
  CHECK(driver->low_level_config().name == "a");
  PlaneEnv plane(*LoadHighPolicy(high).experts, 3);
  std::vector<float> obs(3 * 48), actions(3 * 12);
  plane.env->GetObservations(obs);
  for (int i = 0; i < 3; ++i) driver->ResetEpisode(i);
  driver->Act(*plane.env, obs, actions);
  for (int i = 0; i < 3; ++i) {
    CHECK(driver->active_expert(i) >= 0);
    CHECK(driver->expert_weights(i).size() == 2);
    CHECK(driver->remaining_decision_steps(i) >= 1);
  }
  // An environment whose observation differs from the experts' (height samples added) is refused.
  {
    const LoadedHighPolicy loaded = LoadHighPolicy(high);
    const ExpertSet& experts = *loaded.experts;
    auto env_config =
        mtac::env::EvaluationEnvConfig(experts.low_level_config().env, 3, 5.0, "plane");
    env_config.observations.measure_heights = true;
    mtac::env::LocomotionEnv perceptive(env_config, plane.model, nullptr, 1, 1);
    perceptive.Reset();
    std::vector<float> wide(3 * static_cast<size_t>(perceptive.observation_size()));
    perceptive.GetObservations(wide);
    CHECK_THROWS_WITH(driver->Act(perceptive, wide, actions),
                      Catch::Contains("differ from the environment's"));
    PlaneEnv two(experts, 2);  // a driver built for 3 robots refuses a batch of 2
    std::vector<float> obs2(2 * 48), actions2(2 * 12);
    two.env->GetObservations(obs2);
    CHECK_THROWS_WITH(driver->Act(*two.env, obs2, actions2),
                      Catch::Contains("built for 3 robots, the environment has 2"));
  }
  PlayOptions o;
  o.policy = high;
  o.duration_s = 0.2;
  o.num_episodes = 2;
  o.out = dir / "play.h5";
  o.num_threads = 1;
  RunPlay(o);
  const auto active = mtac::h5::Reader(o.out).ReadArray<int32_t>("/rollout/active_expert");
  CHECK(active.dims == std::vector<hsize_t>{10, 2});
  for (int32_t k : active.data) CHECK((k == 0 || k == 1));
  const auto confidences = mtac::h5::Reader(o.out).ReadArray<float>("/rollout/expert_confidences");
  CHECK(confidences.dims == std::vector<hsize_t>{10, 2, 2});
  // argmax: the active expert is the one of highest confidence.
  for (int r = 0; r < 20; ++r)
    CHECK(active.data[r] == (confidences.data[2 * r + 1] > confidences.data[2 * r] ? 1 : 0));
}

TEST_CASE("On flat ground the selector learns to prefer the walking expert",
          "[stages][train_high][learning]") {
  const std::string selector = GENERATE(as<std::string>(), "argmax", "categorical");
  INFO("selector " << selector);
  // A flat-ground walker (tests/data/flat_walker.h5: a frozen copy of the flat policy of
  // 2026-12-17, so that retraining artifacts/policies/flat.h5 does not change this test) against
  // a barely trained expert of the same robot and observation layout. The walker's config names
  // its URDF relative to the source tree, so the test runs there (restored on any exit).
  mtac::testing::TempDir dir("train_high_learning");
  const mtac::testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  const std::filesystem::path walker = "tests/data/flat_walker.h5";
  REQUIRE(std::filesystem::exists(walker));
  TrainExpertConfig weak = LoadPolicy(walker).config;
  weak.name = "weak";
  weak.env.num_envs = 4;
  weak.ppo.num_steps_per_env = 4;
  weak.ppo.num_mini_batches = 2;
  weak.ppo.actor_hidden_dims = {16};
  weak.ppo.critic_hidden_dims = {16};
  weak.train.max_iterations = 1;
  const auto weak_path = Train(weak, dir / "weak.h5");
  TrainHighConfig c = TinyHigh({walker, weak_path}, 12);
  c.controller.selector = selector;
  c.controller.d_min_s = 0.4;  // fixed duration: the choice alone is learned
  c.controller.d_max_s = 0.4;
  c.episodes.episode_length_s = 6.0;
  c.episodes.goal_distance_m = 100.0;
  c.episodes.command_speeds_mps = {1.0};
  c.episodes.num_envs_per_terrain = 16;
  c.ppo.num_steps_per_env = 4;
  c.ppo.learning_rate = 3e-3;
  c.ppo.schedule = "fixed";
  const auto out = dir / "high.h5";
  TrainHigh(c, out, false);
  const auto share = Read<double>(out, "/log/expert_share_flat");
  INFO("share of the walker per iteration: " << ::Catch::Detail::stringify(share));
  CHECK(share.front() < 0.7);
  CHECK(share.back() > 0.85);
}

TEST_CASE("The blend and categorical selectors and compact_15 with height samples train and drive",
          "[stages][train_high][variants]") {
  mtac::testing::TempDir dir("train_high_variants");
  const auto& e = Experts();
  TrainHighConfig blend = TinyHigh({e.a, e.b}, 1);
  blend.controller.selector = "blend";
  TrainHighConfig compact = TinyHigh({e.a, e.b}, 1);
  compact.controller.observation = "compact_15";
  compact.controller.height_samples = true;  // 5 x 3 samples
  TrainHighConfig categorical = TinyHigh({e.a, e.b}, 1);
  categorical.controller.selector = "categorical";
  for (const auto& [config, observation_size] :
       {std::pair{blend, 36}, std::pair{compact, 12 + 2 + 15}, std::pair{categorical, 36}}) {
    const auto out = dir / (config.controller.selector + config.controller.observation + ".h5");
    TrainHigh(config, out, false);
    const LoadedHighPolicy policy = LoadHighPolicy(out);
    CHECK(policy.observation_size == observation_size);
    CHECK(policy.action_size == 3);  // two confidences and the duration
    auto driver = LoadPolicyDriver(out, 2);
    PlaneEnv plane(*policy.experts, 2);
    std::vector<float> obs(2 * 48), actions(2 * 12);
    plane.env->GetObservations(obs);
    for (int i = 0; i < 2; ++i) driver->ResetEpisode(i);
    driver->Act(*plane.env, obs, actions);
    for (int i = 0; i < 2; ++i) {
      const auto w = driver->expert_weights(i);
      REQUIRE(w.size() == 2);
      CHECK(w[0] + w[1] == Approx(1.0f));
      if (config.controller.selector == "blend") CHECK(w[0] > 0.0f);
      if (config.controller.selector == "categorical")  // the mode: one-hot
        CHECK(((w[0] == 1.0f && w[1] == 0.0f) || (w[0] == 0.0f && w[1] == 1.0f)));
    }
  }
}
