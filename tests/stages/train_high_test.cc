// train-high: clear errors for missing or incompatible experts, resume equal to an uninterrupted
// run bit for bit, evaluate and play with a high-level policy, the selector and observation
// variants, and on a smoke setting (a walking expert against a barely trained one on flat ground)
// a selector that learns to prefer the walker. The controller itself: mtac_controller_test.cc.

#include <catch2/catch.hpp>

#include "train_high_fixtures.h"

using namespace mtac::stages::fixtures;
using namespace mtac::stages;
using namespace mtac::policy;
using namespace mtac::hrl;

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
