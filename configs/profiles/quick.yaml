# Profile "quick": a fraction of the paper's budget for people iterating (about 15 minutes per
# policy on 2 cores). Terrain is generated at full size in every profile.
terrain: {}
train_expert:
  env:
    num_envs: 512
  ppo:
    actor_hidden_dims: [128, 64, 32]
    critic_hidden_dims: [128, 64, 32]
  train:
    max_iterations: 750
    save_interval: 25
train_high:
  episodes:
    num_envs_per_terrain: 64
  ppo:
    num_steps_per_env: 8
    actor_hidden_dims: [64, 64]
    critic_hidden_dims: [64, 64]
  train:
    max_iterations: 150
    save_interval: 5
evaluate: {}
