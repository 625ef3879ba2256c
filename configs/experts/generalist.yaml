# The generalist baseline ("Generalized PPO" in the paper's tables): one policy trained as
# legged_gym (Rudin et al. 2021) trains ANYmal C rough, on the mixed 10 x 20 curriculum of
# configs/terrain/generalist.yaml, with the same observations, rewards and budget as the experts.
name: generalist
seed: 1
env:
  terrain:
    file: artifacts/terrain/generalist.h5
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
