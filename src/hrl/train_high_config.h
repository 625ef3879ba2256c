#pragma once
// Configuration of `mtac train-high` (configs/high_level.yaml): the frozen experts, the
// controller (selector, observation, duration bounds), the episodes (terrain files, commands,
// goal distance, 25 s limit), the high-level reward, PPO over decisions and the schedule.
// Profiles (configs/profiles/*.yaml, section `train_high`) set the budget.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "hrl/controller_config.h"
#include "hrl/high_level_reward.h"
#include "policy/train_expert_config.h"
#include "rl/ppo_config.h"

namespace mtac::hrl {

struct HighLevelEpisodes {
  double episode_length_s = 25.0;  // Algorithm 2's limit; a robot still short of its goal fails
  // Forward speed commanded toward the goal, drawn per episode (m/s); the heading is held at +x.
  std::vector<double> command_speeds_mps = {0.75, 1.0};
  // Distance from the start to the goal line (m). On a course, the start is a random section
  // boundary and the goal min(start + goal_distance_m, finish_x_m).
  double goal_distance_m = 16.0;
  std::array<double, 2> tile_difficulty_range = {0.0, 1.0};
  // Terrain files, each with its own robots: a file with courses (test map, evaluation rows)
  // gives episodes along its courses; a curriculum gives episodes from the origins of tiles of
  // difficulty in tile_difficulty_range; "plane" gives flat ground.
  std::vector<std::string> terrain_files;
  int num_envs_per_terrain = 64;  // robots per terrain file
  template <class V>
  void Visit(V& v) {
    using config::Check;
    v("episode_length_s", episode_length_s, Check::Positive());
    v("command_speeds_mps", command_speeds_mps, Check::Positive());
    v("goal_distance_m", goal_distance_m, Check::Positive());
    v("tile_difficulty_range", tile_difficulty_range, Check::Range(0.0, 1.0).MinMax());
    v("terrain_files", terrain_files);
    v("num_envs_per_terrain", num_envs_per_terrain, Check::Range(1, 65536));
  }
};

struct TrainHighConfig {
  std::string name = "high_level";
  uint64_t seed = 1;
  std::vector<std::string> experts;  // expert policy files (schema mtac.policy), in expert order
  hrl::ControllerConfig controller;
  HighLevelEpisodes episodes;
  hrl::HighLevelRewardConfig reward;
  // PPO over decisions: num_steps_per_env is the number of decisions per robot per iteration;
  // gamma is the discount per control step, raised to each decision's duration.
  rl::PpoConfig ppo;
  policy::TrainSchedule train;
  template <class V>
  void Visit(V& v) {
    v("name", name, config::Check::FileName());
    v("seed", seed);
    v("experts", experts);
    v("controller", controller);
    v("episodes", episodes);
    v("reward", reward);
    v("ppo", ppo);
    v("train", train);
  }
  std::string Validate() const;
};

}  // namespace mtac::hrl
