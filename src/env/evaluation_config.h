#pragma once
// The environment settings of evaluation and play (docs/evaluation.md): the trained policy's own
// observation, reward and command layout, with every source of randomness that is not part of the
// trial removed: no observation noise, no pushes, friction 1, no added mass, the default pose at
// rest, no curriculum, fixed commands.

#include "env/env_config.h"

namespace mtac::env {

inline EnvConfig EvaluationEnvConfig(const EnvConfig& trained, int num_envs, double duration_s,
                                     const std::string& terrain_file) {
  EnvConfig c = trained;
  c.num_envs = num_envs;
  c.episode_length_s = duration_s + 1.0;  // the caller stops at duration_s, before any time-out
  c.terrain.file = terrain_file;
  c.terrain.curriculum = false;
  c.terrain.spawn_jitter_m = 0.0;
  c.observations.noise.add_noise = false;
  c.domain_rand.push_robots = false;
  c.domain_rand.randomize_friction = false;
  c.domain_rand.randomize_base_mass = false;
  c.init_state.init_at_random_ep_len = false;
  c.init_state.base_velocity_range = 0.0;
  c.init_state.joint_pos_scale = {1.0, 1.0};
  return c;
}

}  // namespace mtac::env
