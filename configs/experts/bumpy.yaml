# Expert "bumpy": the paper's bumpy-ground expert: random bumps whose height range grows with difficulty (paper Sec. III.C), 10 x 10 curriculum from configs/terrain/bumpy.yaml
# with legged_gym's game-inspired promotion and demotion. Blind (48 proprioceptive observations),
# legged_gym's ANYmal C rough rewards (all defaults), always-positive reward. Budget: the profile.
name: bumpy
seed: 1
env:
  terrain:
    file: artifacts/terrain/bumpy.h5
    curriculum: true
ppo:
  init_noise_std: 0.3
