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
# The committed policies were trained with capsules sampled as spheres and the LU contact solve:
# pinned here so that they stay up to date (docs/simulation.md, "Contact method"). The retraining
# on the new physics removes this pin, and with it trains on segment capsules and the Cholesky
# solve.
sim:
  contact:
    method: {capsules: sampled_spheres, implicit_solve: lu}
