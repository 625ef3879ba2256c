# Expert "stairs": the paper's stairs expert: stair pyramids and stair pits (paper Sec. III.C), 10 x 10 curriculum from configs/terrain/stairs.yaml
# with legged_gym's game-inspired promotion and demotion. Blind (48 proprioceptive observations),
# legged_gym's ANYmal C rough rewards (all defaults), always-positive reward. Budget: the profile.
name: stairs
seed: 1
env:
  terrain:
    file: artifacts/terrain/stairs.h5
    curriculum: true
ppo:
  init_noise_std: 0.3
