// train-expert end to end on a tiny flat-ground config: a valid policy file, resume equal to an
// uninterrupted run bit for bit, and bad input rejected before training starts.

#include "stages/train_expert_stage.h"

#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <fstream>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "core/up_to_date.h"
#include "policy/policy_file.h"
#include "policy/train_expert_continuation.h"
#include "test_util.h"

using namespace mtac::stages;
using namespace mtac::policy;

namespace {

TrainExpertConfig Tiny(int iterations) {
  TrainExpertConfig c = mtac::config::LoadFromText<TrainExpertConfig>(R"(
name: tiny
seed: 3
sim: {urdf: )" + std::string(MTAC_SOURCE_DIR) + R"(/configs/robots/anymal_c.urdf}
env:
  num_envs: 4
  episode_length_s: 0.3
  terrain: {file: plane, curriculum: false}
  domain_rand: {push_interval_s: 0.2}
ppo:
  num_steps_per_env: 6
  num_mini_batches: 2
  actor_hidden_dims: [16]
  critic_hidden_dims: [16]
  init_noise_std: 0.3
train: {save_interval: 1}
)",
                                                                      "tiny.yaml");
  c.train.max_iterations = iterations;
  return c;
}

TrainExpertSummary Train(const TrainExpertConfig& c, const std::filesystem::path& out,
                         bool resume) {
  TrainExpertOptions o;
  o.out = out;
  o.resume = resume;
  o.quiet = true;
  o.num_threads = 2;
  return RunTrainExpert(c, mtac::config::ToYaml(c), o);
}

template <class T>
std::vector<T> Read(const std::filesystem::path& path, const std::string& name) {
  return mtac::h5::Reader(path).ReadArray<T>(name).data;
}

}  // namespace

TEST_CASE("A tiny training run writes a loadable policy with provenance and a log",
          "[stages][train_expert]") {
  mtac::testing::TempDir dir("train_expert_run");
  const auto out = dir / "tiny.h5";
  const TrainExpertSummary s = Train(Tiny(2), out, false);
  CHECK(s.iterations_done == 2);
  const LoadedPolicy policy = LoadPolicy(out);
  CHECK(policy.observation_size == 48);
  CHECK(policy.action_size == 12);
  CHECK(policy.iteration == 2);
  CHECK(policy.config.name == "tiny");
  const auto p = mtac::ReadProvenance(mtac::h5::Reader(out));
  CHECK(p.schema == "mtac.policy");
  CHECK(p.stage == "train-expert");
  CHECK(Read<double>(out, "/log/iteration") == std::vector<double>{1.0, 2.0});
  CHECK(std::filesystem::exists(dir / "tiny_log.csv"));
  // How the config was composed is recorded for reports.
  TrainExpertOptions o;
  o.out = dir / "recipe.h5";
  o.quiet = true;
  o.recipe = {"smoke", {"train.max_iterations=1"}};
  RunTrainExpert(Tiny(1), mtac::config::ToYaml(Tiny(1)), o);
  const auto recipe = mtac::ReadConfigRecipe(mtac::h5::Reader(o.out));
  REQUIRE(recipe.has_value());
  CHECK(recipe->profile == "smoke");
  CHECK(recipe->overrides == std::vector<std::string>{"train.max_iterations=1"});
}

TEST_CASE("Resuming after k iterations equals the uninterrupted run bit for bit",
          "[stages][train_expert][resume]") {
  mtac::testing::TempDir dir("train_expert_resume");
  const auto straight = dir / "straight.h5";
  const auto resumed = dir / "resumed.h5";
  Train(Tiny(4), straight, false);
  Train(Tiny(2), resumed, false);
  Train(Tiny(4), resumed, true);
  mtac::h5::Reader a(straight), b(resumed);
  for (const char* name :
       {"/actor/layer_0/weight", "/actor/layer_1/bias", "/critic/layer_0/weight", "/policy/std",
        "/optimizer/exp_avg/actor/layer_0/weight", "/optimizer/exp_avg_sq/policy/std"}) {
    INFO(name);
    REQUIRE(a.Has(name));
    CHECK(a.ReadArray<float>(name).data == b.ReadArray<float>(name).data);
  }
  CHECK(a.ReadScalar<double>("/optimizer/learning_rate") ==
        b.ReadScalar<double>("/optimizer/learning_rate"));
  for (const char* name : {"/env_state/sim/q", "/env_state/sim/u", "/env_state/sim/time_s",
                           "/env_state/action", "/env_state/robot/episode_step",
                           "/env_state/robot/command/lin_vel_x_mps", "/env_state/rng/cached_normal",
                           "/log/mean_step_reward", "/log/kl", "/log/lin_vel_error_mps"}) {
    INFO(name);
    CHECK(a.ReadArray<double>(name).data == b.ReadArray<double>(name).data);
  }
  CHECK(a.ReadArray<float>("/env_state/observations").data ==
        b.ReadArray<float>("/env_state/observations").data);
  CHECK(a.ReadArray<uint64_t>("/env_state/rng/state").data ==
        b.ReadArray<uint64_t>("/env_state/rng/state").data);
}

TEST_CASE("A run from before the per-level curriculum columns resumes, with them unknown",
          "[stages][train_expert][resume]") {
  mtac::testing::TempDir dir("train_expert_old_log");
  const auto straight = dir / "straight.h5";
  const auto old = dir / "old.h5";
  Train(Tiny(3), straight, false);
  Train(Tiny(2), old, false);
  {  // what a checkpoint written before 2026-12-17 lacks
    const hid_t file = H5Fopen(old.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    for (const char* name : {"/log/level_episodes_0", "/log/level_falls_0",
                             "/log/level_promotions_0", "/log/level_demotions_0"})
      REQUIRE(H5Ldelete(file, name, H5P_DEFAULT) >= 0);
    H5Fclose(file);
  }
  REQUIRE_FALSE(mtac::h5::Reader(old).Has("/log/level_episodes_0"));
  Train(Tiny(3), old, true);
  const auto episodes = Read<double>(old, "/log/level_episodes_0");
  REQUIRE(episodes.size() == 3);
  CHECK(std::isnan(episodes[0]));
  CHECK(std::isnan(episodes[1]));
  CHECK(episodes[2] == Read<double>(straight, "/log/level_episodes_0")[2]);
  // Everything else continues as the uninterrupted run.
  CHECK(Read<float>(old, "/actor/layer_0/weight") ==
        Read<float>(straight, "/actor/layer_0/weight"));
  CHECK(Read<double>(old, "/log/mean_step_reward") ==
        Read<double>(straight, "/log/mean_step_reward"));
}

TEST_CASE("A reward schedule changes the rewards, resumes exactly and leaves old configs alone",
          "[stages][train_expert][reward_schedule]") {
  mtac::testing::TempDir dir("train_expert_schedule");
  // No schedule: the YAML has no reward_schedule key (fingerprints of older policies hold).
  CHECK(mtac::config::ToYaml(Tiny(1)).find("reward_schedule") == std::string::npos);
  auto scheduled = [](int iterations) {
    TrainExpertConfig c = Tiny(iterations);
    c.env.rewards.scales.feet_air_time = 0.0;
    c.env.rewards.scales.tracking_lin_vel = 1.0;
    c.reward_schedule = {{"tracking_lin_vel", 0.0, 3, 3}};  // off from iteration 3
    return c;
  };
  const std::string yaml = mtac::config::ToYaml(scheduled(4));
  CHECK(yaml.find("reward_schedule") != std::string::npos);
  CHECK(mtac::config::ToYaml(mtac::config::LoadFromText<TrainExpertConfig>(yaml, "s.yaml")) ==
        yaml);
  const auto straight = dir / "straight.h5";
  const auto resumed = dir / "resumed.h5";
  Train(scheduled(8), straight, false);
  Train(scheduled(4), resumed, false);
  Train(scheduled(8), resumed, true);
  // Per-term rewards are logged per finished episode (15 steps, 2.5 iterations of 6 steps): the
  // term's scale is 0 from iteration 3 on, so episodes ending from iteration 6 on have none of it.
  const auto a = Read<double>(straight, "/log/reward_tracking_lin_vel");
  REQUIRE(a.size() == 8);
  CHECK(a[0] + a[1] > 0.0);
  CHECK(a[6] == 0.0);
  CHECK(a[7] == 0.0);
  CHECK(Read<double>(resumed, "/log/reward_tracking_lin_vel") == a);
  CHECK(Read<float>(straight, "/actor/layer_0/weight") ==
        Read<float>(resumed, "/actor/layer_0/weight"));
  // Another schedule is another experiment: no resuming into it.
  TrainExpertConfig other = scheduled(10);
  other.reward_schedule[0].scale = 0.5;
  CHECK_THROWS_WITH(Train(other, resumed, true), Catch::Contains("cannot resume"));
  CHECK_THROWS_WITH(mtac::config::LoadFromText<TrainExpertConfig>(
                        "reward_schedule: [{term: nope, scale: 1, start_iteration: 1, "
                        "end_iteration: 2}]",
                        "bad.yaml"),
                    Catch::Contains("reward_schedule[0].term: 'nope' is not a reward term"));
}

TEST_CASE("Ending the reward clip lets negative step rewards through from that iteration",
          "[stages][train_expert][reward_schedule]") {
  mtac::testing::TempDir dir("train_expert_clip");
  CHECK(mtac::config::ToYaml(Tiny(1)).find("only_positive_rewards_until_iteration") ==
        std::string::npos);
  TrainExpertConfig c = Tiny(3);
  c.env.rewards.scales.torques = -1.0;  // outweighs every positive term at every step
  c.only_positive_rewards_until_iteration = 1;
  CHECK(c.RewardsAt(1).only_positive_rewards);
  CHECK_FALSE(c.RewardsAt(2).only_positive_rewards);
  Train(c, dir / "clip.h5", false);
  const auto reward = Read<double>(dir / "clip.h5", "/log/mean_step_reward");
  REQUIRE(reward.size() == 3);
  CHECK(reward[0] == 0.0);  // clipped (termination has scale 0)
  CHECK(reward[1] < 0.0);
  CHECK(reward[2] < 0.0);
  c.env.rewards.only_positive_rewards = false;
  CHECK_THAT(c.Validate(), Catch::Contains("only_positive_rewards_until_iteration: expected 0 "
                                           "when env.rewards.only_positive_rewards is false"));
}

TEST_CASE("A run continues under schedules changed after its last iteration, as if uninterrupted",
          "[stages][train_expert][resume]") {
  mtac::testing::TempDir dir("train_expert_continue");
  // B extends A's curriculum from iteration 3 on: tracking_lin_vel off, then no reward clip.
  auto extended = [](int iterations) {
    TrainExpertConfig c = Tiny(iterations);
    c.reward_schedule = {{"tracking_lin_vel", 0.0, 3, 3}};
    c.only_positive_rewards_until_iteration = 3;
    return c;
  };
  const auto straight = dir / "straight.h5";
  const auto continued = dir / "continued.h5";
  Train(extended(5), straight, false);
  Train(Tiny(2), continued, false);
  CHECK(ContinuationProblem(Tiny(2), extended(5), 2).empty());
  CHECK(StoredRunProblem(continued, extended(5)).empty());
  CHECK_THAT(StoredRunProblem(continued, extended(2)),
             Catch::Contains("it has 2 iterations, train.max_iterations is 2"));
  Train(extended(5), continued, true);
  for (const char* name : {"/actor/layer_0/weight", "/critic/layer_0/weight", "/policy/std"}) {
    INFO(name);
    CHECK(Read<float>(straight, name) == Read<float>(continued, name));
  }
  CHECK(Read<double>(straight, "/log/mean_step_reward") ==
        Read<double>(continued, "/log/mean_step_reward"));
  // The policy file now carries B's config and fingerprint: B finds it up to date.
  CHECK(LoadPolicy(continued).config.only_positive_rewards_until_iteration == 3);
  const TrainExpertConfig b = extended(5);
  CHECK(mtac::CheckFreshness(continued, TrainExpertHeader(b, mtac::config::ToYaml(b), true, -1))
            .freshness == mtac::Freshness::kUpToDate);
  // Changes that reach a trained iteration are refused, naming the first one.
  CHECK_THAT(ContinuationProblem(Tiny(3), extended(5), 3),
             Catch::Contains("reward_schedule changes the scales of iteration 3, which the "
                             "policy has already trained (3 iterations)"));
  TrainExpertConfig clip_only = Tiny(5);
  clip_only.only_positive_rewards_until_iteration = 2;
  CHECK_THAT(ContinuationProblem(Tiny(3), clip_only, 3),
             Catch::Contains("only_positive_rewards_until_iteration changes the clip of "
                             "iteration 3"));
  TrainExpertConfig other = extended(5);
  other.env.rewards.scales.torques = -1.0;
  CHECK_THAT(ContinuationProblem(Tiny(2), other, 2),
             Catch::Contains("another config: env.rewards.scales.torques is -1.0 here, -1e-05 in "
                             "the file"));
  CHECK_THAT(StoredRunProblem(dir / "missing.h5", extended(5)), Catch::Contains("no such file"));
}

TEST_CASE("A schedule continues a run when it agrees with it on every trained iteration",
          "[stages][train_expert][resume]") {
  TrainExpertConfig ramp = Tiny(3000);
  ramp.env.rewards.scales.feet_air_time = 1.0;
  ramp.reward_schedule = {{"feet_air_time", 10.0, 451, 651}};
  CHECK(ContinuationProblem(ramp, ramp, 3000).empty());
  // A ramp leaves its start iteration at the base value: the first change is one later.
  const TrainExpertConfig fixed = [&] {
    TrainExpertConfig c = ramp;
    c.reward_schedule.clear();
    return c;
  }();
  CHECK(ContinuationProblem(fixed, ramp, 451).empty());
  CHECK_THAT(ContinuationProblem(fixed, ramp, 3000),
             Catch::Contains("changes the scales of iteration 452"));
  // Extending the curriculum after iteration 2000 keeps a 2000-iteration run valid.
  TrainExpertConfig extended = ramp;
  extended.reward_schedule.push_back({"feet_air_time", 20.0, 2001, 2001});
  CHECK(ContinuationProblem(ramp, extended, 2000).empty());
  CHECK_THAT(ContinuationProblem(ramp, extended, 2500),
             Catch::Contains("changes the scales of iteration 2001"));
  // A ramp to the value already in force changes nothing.
  TrainExpertConfig same_value = fixed;
  same_value.reward_schedule = {{"torques", fixed.env.rewards.scales.torques, 5, 9}};
  CHECK(ContinuationProblem(fixed, same_value, 100).empty());
}

TEST_CASE("A run whose inputs changed since it was written is neither continued nor resumed",
          "[stages][train_expert][resume]") {
  mtac::testing::TempDir dir("train_expert_stale_input");
  const auto urdf = dir / "robot.urdf";
  std::filesystem::copy_file(std::string(MTAC_SOURCE_DIR) + "/configs/robots/anymal_c.urdf", urdf);
  auto config = [&](int iterations) {
    TrainExpertConfig c = Tiny(iterations);
    c.sim.urdf = urdf.string();
    return c;
  };
  const auto out = dir / "run.h5";
  Train(config(2), out, false);
  TrainExpertConfig later = config(4);
  later.only_positive_rewards_until_iteration = 3;
  CHECK(StoredRunProblem(out, later).empty());
  {  // the robot file changes: the stored run is no longer one of this robot
    std::ofstream append(urdf, std::ios::app);
    append << "<!-- edited -->\n";
  }
  CHECK_THAT(StoredRunProblem(out, later),
             Catch::Contains("written by another stage version or from other inputs"));
  CHECK_THROWS_WITH(Train(config(4), out, true), Catch::Contains("cannot resume: it was written"));
}

TEST_CASE("Bad input fails before training, naming the file", "[stages][train_expert]") {
  mtac::testing::TempDir dir("train_expert_bad");
  TrainExpertConfig c = Tiny(1);
  c.env.terrain.file = (dir / "missing_terrain.h5").string();
  CHECK_THROWS_WITH(Train(c, dir / "x.h5", false),
                    Catch::Contains("missing_terrain.h5: file not found"));
  c = Tiny(1);
  c.sim.urdf = (dir / "missing.urdf").string();
  CHECK_THROWS_WITH(Train(c, dir / "x.h5", false), Catch::Contains("missing.urdf"));
  CHECK_FALSE(std::filesystem::exists(dir / "x.h5"));
  // Resuming with another config is refused.
  Train(Tiny(1), dir / "y.h5", false);
  TrainExpertConfig other = Tiny(2);
  other.env.rewards.scales.torques = -1.0;
  CHECK_THROWS_WITH(Train(other, dir / "y.h5", true), Catch::Contains("cannot resume"));
  CHECK_THROWS_WITH(
      mtac::config::LoadFromText<TrainExpertConfig>(
          "env: {num_envs: 2}\nppo: {num_steps_per_env: 1, num_mini_batches: 4}", "t.yaml"),
      Catch::Contains("ppo.num_mini_batches: expected at most"));
}
