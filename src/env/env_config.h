#pragma once
// Configuration of the locomotion environment (YAML section `env` of a training config):
// terrain and its curriculum, episode and commands, observations, rewards, terminations, resets
// and domain randomisation. Defaults are legged_gym's ANYmal C rough settings
// (docs/previous_work.md, sections 1.6-4).

#include <array>
#include <string>
#include <vector>

#include "core/config.h"
#include "env/commands.h"
#include "env/observations.h"
#include "env/reward_config.h"

namespace mtac::env {

struct TerrainUse {
  // A terrain artifact (artifacts/terrain/NAME.h5), or "plane" for flat ground.
  std::string file = "plane";
  bool curriculum = true;          // the game-inspired rule (docs/previous_work.md, section 1.7)
  int max_init_terrain_level = 5;  // initial levels drawn from {0..this} with the curriculum
  double spawn_jitter_m = 1.0;  // uniform +-jitter in x and y around the tile origin (tiles only)
  template <class V>
  void Visit(V& v) {
    v("file", file);
    v("curriculum", curriculum);
    v("max_init_terrain_level", max_init_terrain_level, config::Check::Range(0, 100));
    v("spawn_jitter_m", spawn_jitter_m, config::Check::NonNegative());
  }
};

struct InitStateConfig {
  double base_height_m = 0.6;                          // above the spawn origin
  std::array<double, 2> joint_pos_scale = {0.5, 1.5};  // q_default * U(lo, hi) per joint
  double base_velocity_range = 0.5;   // each of 6 base velocity components U(-r, r)
  bool init_at_random_ep_len = true;  // de-synchronise time-outs at the start
  template <class V>
  void Visit(V& v) {
    v("base_height_m", base_height_m);
    v("joint_pos_scale", joint_pos_scale, config::Check().MinMax());
    v("base_velocity_range", base_velocity_range, config::Check::NonNegative());
    v("init_at_random_ep_len", init_at_random_ep_len);
  }
};

struct TerminationConfig {
  std::vector<std::string> terminate_after_contacts_on = {"base"};  // body name substrings
  std::vector<std::string> penalize_contacts_on = {"THIGH", "SHANK"};
  double termination_contact_force_N = 1.0;
  double collision_contact_force_N = 0.1;
  double foot_contact_force_N = 1.0;  // vertical force counted as a foot contact
  template <class V>
  void Visit(V& v) {
    v("terminate_after_contacts_on", terminate_after_contacts_on);
    v("penalize_contacts_on", penalize_contacts_on);
    v("termination_contact_force_N", termination_contact_force_N, config::Check::NonNegative());
    v("collision_contact_force_N", collision_contact_force_N, config::Check::NonNegative());
    v("foot_contact_force_N", foot_contact_force_N, config::Check::NonNegative());
  }
};

struct DomainRandConfig {
  bool randomize_friction = true;
  std::array<double, 2> friction_range = {0.5, 1.25};
  int num_friction_buckets = 64;
  bool randomize_base_mass = true;
  std::array<double, 2> added_mass_range_kg = {-5.0, 5.0};
  bool push_robots = true;
  double push_interval_s = 15.0;
  double max_push_vel_xy_mps = 1.0;
  template <class V>
  void Visit(V& v) {
    v("randomize_friction", randomize_friction);
    v("friction_range", friction_range, config::Check::NonNegative().MinMax());
    v("num_friction_buckets", num_friction_buckets, config::Check::Range(1, 65536));
    v("randomize_base_mass", randomize_base_mass);
    v("added_mass_range_kg", added_mass_range_kg, config::Check().MinMax());
    v("push_robots", push_robots);
    v("push_interval_s", push_interval_s, config::Check::Positive());
    v("max_push_vel_xy_mps", max_push_vel_xy_mps, config::Check::NonNegative());
  }
};

struct EnvConfig {
  int num_envs = 1024;
  double episode_length_s = 20.0;
  double clip_actions = 100.0;
  TerrainUse terrain;
  CommandConfig commands;
  ObservationConfig observations;
  RewardConfig rewards;
  TerminationConfig termination;
  InitStateConfig init_state;
  DomainRandConfig domain_rand;
  template <class V>
  void Visit(V& v) {
    v("num_envs", num_envs, config::Check::Range(1, 65536));
    v("episode_length_s", episode_length_s, config::Check::Positive());
    v("clip_actions", clip_actions, config::Check::Positive());
    v("terrain", terrain);
    v("commands", commands);
    v("observations", observations);
    v("rewards", rewards);
    v("termination", termination);
    v("init_state", init_state);
    v("domain_rand", domain_rand);
  }
};

}  // namespace mtac::env
