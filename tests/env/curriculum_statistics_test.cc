// The per-level curriculum outcomes the training log records: every ended curriculum episode is
// counted at the level it was played on, once, with its fall and its promotion or demotion.

#include <catch2/catch.hpp>

#include <memory>
#include <numeric>
#include <vector>

#include "core/config.h"
#include "env/locomotion_env.h"
#include "sim/robot_model.h"
#include "terrain/layouts.h"

using namespace mtac::env;

TEST_CASE("Curriculum episodes are counted per level with their falls, promotions and demotions",
          "[env][curriculum]") {
  const auto model = std::make_shared<const mtac::sim::RobotModel>(
      mtac::sim::LoadRobotModel(mtac::sim::SimConfig{}, MTAC_SOURCE_DIR));
  const auto terrain = std::make_shared<const mtac::terrain::TerrainMap>(
      mtac::terrain::BuildTerrain(mtac::config::LoadFromText<mtac::terrain::TerrainConfig>(
          "raster: {border_size_m: 3.0}\n"
          "curriculum: {num_rows: 4, num_cols: 2, families: [{family: stairs_pit, proportion: "
          "1}]}",
          "test.yaml")));
  EnvConfig c;
  c.num_envs = 8;
  c.terrain.curriculum = true;
  c.terrain.max_init_terrain_level = 3;
  c.episode_length_s = 0.5;
  c.init_state.init_at_random_ep_len = false;
  c.domain_rand.push_robots = false;
  c.terrain.spawn_jitter_m = 0.0;
  c.commands.lin_vel_x_mps = {1.0, 1.0};  // asks for 0.25 m in an episode of 0.5 s
  c.commands.lin_vel_y_mps = {0.0, 0.0};
  LocomotionEnv env(c, model, terrain, 3, 1);
  REQUIRE(env.num_terrain_levels() == 4);
  std::vector<float> obs(env.num_envs() * env.observation_size()), rewards(env.num_envs());
  std::vector<float> actions(env.num_envs() * env.action_size(), 0.0f);
  std::vector<uint8_t> dones(env.num_envs()), time_outs(env.num_envs());
  const StepOutput out{obs, rewards, dones, time_outs};
  // Three episodes of 26 steps each for every robot: standing still, no robot walks 4 m.
  long ended = 0;
  for (int step = 0; step < 80; ++step) {
    env.Step(actions, out);
    for (uint8_t d : dones) ended += d;
  }
  const EnvStatistics s = env.TakeStatistics();
  const auto total = [](const std::vector<long>& v) {
    return std::accumulate(v.begin(), v.end(), 0L);
  };
  REQUIRE(s.level_episodes.size() == 4);
  CHECK(ended == 3 * 8);
  CHECK(total(s.level_episodes) == s.num_episodes);
  CHECK(total(s.level_episodes) == ended);
  CHECK(total(s.level_falls) == s.num_terminations);
  CHECK(total(s.level_promotions) == 0);
  for (int l = 0; l < 4; ++l) CHECK(s.level_falls[l] <= s.level_episodes[l]);
  // Standing still against 1 m/s is a demotion on every level (at level 0 the level stays 0).
  for (int l = 0; l < 4; ++l) CHECK(s.level_demotions[l] == s.level_episodes[l]);
  CHECK(s.level_episodes[3] > 0);
  // The counters start again after TakeStatistics().
  const EnvStatistics again = env.TakeStatistics();
  CHECK(total(again.level_episodes) == 0);
  REQUIRE(again.level_episodes.size() == 4);
}
