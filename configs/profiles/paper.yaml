# Profile "paper": the paper's settings (1024 robots, 24 steps per iteration, 1500 iterations,
# 20 s episodes). Terrain is generated at full size in every profile.
terrain: {}
train_expert:
  env:
    num_envs: 1024
  train:
    max_iterations: 1500
    save_interval: 50
