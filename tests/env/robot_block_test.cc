// A block of the robots (env::RobotBlock, the part of the batch one rank simulates under mpirun,
// docs/cluster.md) is those robots of the whole batch: the same observations, rewards and dones
// step after step, statistics whose combination in robot order is the whole batch's to the bit,
// and saved states that merge into the whole batch's state and load back into blocks; with either
// actuator (sim.actuator.model).

#include <catch2/catch.hpp>

#include <cstdlib>
#include <memory>
#include <vector>

#include "core/config.h"
#include "core/hdf5_file.h"
#include "env/locomotion_env.h"
#include "sim/robot_model.h"
#include "terrain/layouts.h"
#include "test_util.h"

using namespace mtac::env;

namespace {

struct Rollout {
  std::vector<float> obs, rewards, actions;
  std::vector<uint8_t> dones, time_outs;
  explicit Rollout(const LocomotionEnv& env)
      : obs(env.num_envs() * env.observation_size()),
        rewards(env.num_envs()),
        actions(env.num_envs() * env.action_size()),
        dones(env.num_envs()),
        time_outs(env.num_envs()) {}
  void Step(LocomotionEnv& env) { env.Step(actions, {obs, rewards, dones, time_outs}); }
};

// The actions of robot `robot` (of the whole batch) at `step`: a function of both alone.
void FillActions(const LocomotionEnv& env, int step, std::vector<float>& actions) {
  for (int i = 0; i < env.num_envs(); ++i) {
    mtac::Rng rng(1000 * step + env.first_env() + i);
    for (int k = 0; k < env.action_size(); ++k)
      actions[static_cast<size_t>(i) * env.action_size() + k] =
          static_cast<float>(rng.Uniform(-1.5, 1.5));
  }
}

}  // namespace

TEST_CASE("a block of robots is those robots of the whole batch", "[env][block]") {
  // With the PD and with the actuator network, whose LSTM states are robot state too.
  mtac::sim::SimConfig sim;
  sim.actuator.model = GENERATE(as<std::string>{}, "pd", "network");
  INFO("actuator " << sim.actuator.model);
  const auto model = std::make_shared<const mtac::sim::RobotModel>(
      mtac::sim::LoadRobotModel(sim, MTAC_SOURCE_DIR));
  const auto terrain = std::make_shared<const mtac::terrain::TerrainMap>(
      mtac::terrain::BuildTerrain(mtac::config::LoadFromText<mtac::terrain::TerrainConfig>(
          "raster: {border_size_m: 3.0}\ncurriculum: {num_rows: 3, num_cols: 3}", "test.yaml")));
  EnvConfig c;
  c.num_envs = 7;
  c.terrain.curriculum = true;
  c.episode_length_s = 0.4;  // episodes end, curriculum moves and resets happen
  LocomotionEnv whole(c, model, terrain, 5, 2);
  LocomotionEnv a(c, model, terrain, 5, 1, RobotBlock{0, 3});
  LocomotionEnv b(c, model, terrain, 5, 1, RobotBlock{3, 4});
  REQUIRE(b.first_env() == 3);
  REQUIRE(b.num_envs() == 4);
  REQUIRE(b.total_envs() == 7);
  Rollout w(whole), ra(a), rb(b);
  const int obs = whole.observation_size();
  for (int step = 0; step < 40; ++step) {
    FillActions(whole, step, w.actions);
    FillActions(a, step, ra.actions);
    FillActions(b, step, rb.actions);
    w.Step(whole);
    ra.Step(a);
    rb.Step(b);
    INFO("step " << step);
    REQUIRE(std::vector<float>(w.obs.begin(), w.obs.begin() + 3 * obs) == ra.obs);
    REQUIRE(std::vector<float>(w.obs.begin() + 3 * obs, w.obs.end()) == rb.obs);
    REQUIRE(std::vector<float>(w.rewards.begin(), w.rewards.begin() + 3) == ra.rewards);
    REQUIRE(std::vector<uint8_t>(w.dones.begin() + 3, w.dones.end()) == rb.dones);
  }
  for (int i = 0; i < 4; ++i) {
    CHECK(whole.terrain_level(3 + i) == b.terrain_level(i));
    CHECK(whole.command(3 + i).lin_vel_x_mps == b.command(i).lin_vel_x_mps);
  }

  SECTION("statistics") {
    const StatisticsParts pa = a.TakeStatisticsParts(), pb = b.TakeStatisticsParts();
    std::vector<int64_t> counts = pa.counts;
    counts.insert(counts.end(), pb.counts.begin(), pb.counts.end());
    std::vector<double> sums = pa.robot_sums;
    sums.insert(sums.end(), pb.robot_sums.begin(), pb.robot_sums.end());
    const EnvStatistics s = CombineStatistics(counts, sums, whole.num_terrain_levels());
    const EnvStatistics t = whole.TakeStatistics();
    CHECK(t.num_steps == 7 * 40);
    CHECK(s.num_steps == t.num_steps);
    CHECK(s.num_episodes == t.num_episodes);
    CHECK(s.level_counts == t.level_counts);
    CHECK(s.level_promotions == t.level_promotions);
    CHECK(s.sum_reward == t.sum_reward);  // exact: the same additions in the same order
    CHECK(s.sum_lin_vel_error_mps == t.sum_lin_vel_error_mps);
    CHECK(s.episode_reward_terms == t.episode_reward_terms);
  }
  SECTION("saved states merge into the whole batch's and load back into blocks") {
    mtac::testing::TempDir dir("robot_block");
    for (auto [env, name] : {std::pair{&whole, "whole.h5"}, {&a, "a.h5"}, {&b, "b.h5"}}) {
      mtac::h5::Writer w(dir / name);
      env->SaveState(w, "/env_state");
      w.Commit();
    }
    {
      const mtac::h5::Reader ra_file(dir / "a.h5"), rb_file(dir / "b.h5");
      mtac::h5::Writer w(dir / "merged.h5");
      LocomotionEnv::MergeBlockStates({&ra_file, &rb_file}, "/env_state", w);
      w.Commit();
    }
    // h5diff, an independent reader: every dataset of the merged state equals the whole's.
    const std::string command = "h5diff -q '" + (dir / "whole.h5").string() + "' '" +
                                (dir / "merged.h5").string() + "' > /dev/null";
    CHECK(std::system(command.c_str()) == 0);
    // A block of another split loads its rows of the whole batch and goes on as the batch does.
    LocomotionEnv c2(c, model, terrain, 5, 1, RobotBlock{2, 5});
    c2.LoadState(mtac::h5::Reader(dir / "merged.h5"), "/env_state");
    Rollout rc(c2);
    for (int step = 40; step < 50; ++step) {
      FillActions(whole, step, w.actions);
      FillActions(c2, step, rc.actions);
      w.Step(whole);
      rc.Step(c2);
      REQUIRE(std::vector<float>(w.obs.begin() + 2 * obs, w.obs.end()) == rc.obs);
      REQUIRE(std::vector<float>(w.rewards.begin() + 2, w.rewards.end()) == rc.rewards);
    }
  }
  SECTION("a block outside the batch is an error") {
    CHECK_THROWS_WITH(LocomotionEnv(c, model, terrain, 5, 1, RobotBlock{5, 3}),
                      Catch::Contains("robot block [5, 8) is not inside the 7 robots"));
  }
}
