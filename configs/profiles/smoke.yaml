# Profile "smoke": the smallest settings that exercise every stage end to end in seconds (tests,
# `make all-experiments PROFILE=smoke`). One section per stage; a stage reads only its own.
terrain:
  raster:
    border_size_m: 3.0
  curriculum:
    num_rows: 2
    num_cols: 2
  eval_rows:
    num_sections: 2
    num_realizations: 1
  test_map:
    num_maps: 1
    num_sections: 2
    bands:
      num_maps: 1
train_expert:
  env:
    num_envs: 8
    episode_length_s: 2.0
  ppo:
    num_steps_per_env: 8
    num_mini_batches: 2
    actor_hidden_dims: [32, 32]
    critic_hidden_dims: [32, 32]
  train:
    max_iterations: 2
    save_interval: 1
train_high:
  episodes:
    num_envs_per_terrain: 4
    goal_distance_m: 4.0
  ppo:
    num_steps_per_env: 2
    num_mini_batches: 2
    actor_hidden_dims: [16]
    critic_hidden_dims: [16]
  train:
    max_iterations: 2
    save_interval: 1
evaluate:
  policy_suffix: _smoke
  rows:
    num_trials: 1
  test_map:
    num_trials: 1
    num_trials_per_band: 1
  trial:
    time_budget_factor: 0.25
