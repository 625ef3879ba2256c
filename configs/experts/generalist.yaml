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
