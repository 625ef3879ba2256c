// mtac play on a tiny trained policy: rollout datasets and their shapes, and bad input.

#include "stages/play_stage.h"

#include <catch2/catch.hpp>

#include "core/hdf5_file.h"
#include "env/feet_air_time.h"
#include "stages/train_expert_stage.h"
#include "test_util.h"

using namespace mtac::stages;
using namespace mtac::policy;

TEST_CASE("play writes (steps x episodes x k) rollouts and a summary", "[stages][play]") {
  mtac::testing::TempDir dir("play");
  TrainExpertConfig c = mtac::config::LoadFromText<TrainExpertConfig>(
      "name: tiny\nsim: {urdf: " + std::string(MTAC_SOURCE_DIR) +
          "/configs/robots/anymal_c.urdf}\nenv: {num_envs: 2, terrain: {file: plane, curriculum: "
          "false}}\n"
          "ppo: {num_steps_per_env: 4, num_mini_batches: 1, actor_hidden_dims: [8], "
          "critic_hidden_dims: [8]}\n"
          "train: {max_iterations: 1}\n",
      "tiny.yaml");
  TrainExpertOptions train;
  train.out = dir / "tiny.h5";
  train.quiet = true;
  RunTrainExpert(c, mtac::config::ToYaml(c), train);

  PlayOptions o;
  o.policy = dir / "tiny.h5";
  o.duration_s = 0.4;  // 20 policy steps
  o.num_episodes = 3;
  o.out = dir / "play.h5";
  const PlaySummary s = RunPlay(o);
  CHECK(s.num_episodes == 3);
  mtac::h5::Reader r(o.out);
  CHECK(r.ReadArray<double>("/rollout/time_s").dims == std::vector<hsize_t>{20});
  CHECK(r.ReadArray<double>("/rollout/p_GB_G").dims == std::vector<hsize_t>{20, 3, 3});
  CHECK(r.ReadArray<double>("/rollout/joint_target_rad").dims == std::vector<hsize_t>{20, 3, 12});
  CHECK(r.ReadArray<uint8_t>("/rollout/foot_contact").dims == std::vector<hsize_t>{20, 3, 4});
  CHECK(r.ReadArray<uint8_t>("/summary/fell").size() == 3);
  // The air-time figures, recomputed from the recorded contacts with the reward's bookkeeping
  // (fed from the reset on, over each episode's live steps).
  {
    const auto contact = r.ReadArray<uint8_t>("/rollout/foot_contact").data;  // (20, 3, 4)
    const auto alive = r.ReadArray<uint8_t>("/rollout/alive").data;           // (20, 3)
    double sum_air_s = 0.0, term = 0.0;
    long touchdowns = 0, live_steps = 0;
    for (int i = 0; i < 3; ++i) {
      mtac::env::FeetAirTime air(4);
      for (int t = 0; t < 20 && alive[3 * t + i]; ++t) {
        bool c[4];
        for (int f = 0; f < 4; ++f) c[f] = contact[(3 * t + i) * 4 + f] != 0;
        term += air.Update(c, 0.02, 0.5);
        for (double a : air.last_swing_times_s())
          if (a > 0.0) {
            sum_air_s += a;
            ++touchdowns;
          }
        ++live_steps;
      }
    }
    REQUIRE(live_steps > 0);
    CHECK(s.feet_air_time_term_per_s == Approx(term / (live_steps * 0.02)));
    CHECK(s.mean_touchdown_air_time_s == Approx(touchdowns ? sum_air_s / touchdowns : 0.0));
    CHECK(r.ReadScalar<double>("/summary/feet_air_time_term_per_s") == s.feet_air_time_term_per_s);
  }
  // The commanded velocity is recorded as given.
  const auto command = r.ReadArray<double>("/rollout/command").data;
  CHECK(command[0] == 1.0);
  CHECK(command[1] == 0.0);

  // With --heading, the recorded yaw rate is the one each step acted on: none at the start (the
  // reset's command), then the heading controller's 0.5 * (heading - yaw) with the robot still
  // facing +x (the tiny policy hardly turns in one step).
  o.heading_rad = 0.4;
  o.out = dir / "heading.h5";
  RunPlay(o);
  const auto heading = mtac::h5::Reader(o.out).ReadArray<double>("/rollout/command").data;
  for (int i = 0; i < 3; ++i) {
    CHECK(heading[3 * i + 2] == 0.0);                                   // step 1
    CHECK(heading[3 * (3 + i) + 2] == Approx(0.5 * 0.4).margin(0.02));  // step 2
  }
  o.heading_rad.reset();

  o.course = 0;  // a plane has no courses
  CHECK_THROWS_WITH(RunPlay(o), Catch::Contains("--course 0: the terrain has no such course"));
}
