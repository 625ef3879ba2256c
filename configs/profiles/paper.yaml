# Profile "paper": the paper's settings (1024 robots, 24 steps per iteration, 1500 iterations,
# 20 s episodes). Terrain is generated at full size in every profile.
terrain: {}
train_expert:
  env:
    num_envs: 1024
  train:
    max_iterations: 1500
    save_interval: 50
train_high:
  episodes:
    num_envs_per_terrain: 256
  ppo:
    num_steps_per_env: 16
    actor_hidden_dims: [128, 128]
    critic_hidden_dims: [128, 128]
  train:
    max_iterations: 500
    save_interval: 10
evaluate:
  policy_suffix: _paper
