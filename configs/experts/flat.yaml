# Flat-ground walking (the milestone of the train-expert issue): legged_gym's ANYmal C flat task
# (docs/previous_work.md, sections 2-4: flat reward scales, commands resampled every 4 s, yaw-rate
# commands) on a plane, with the initial action std lowered to 0.3 (learning_lessons.md: at 1.0
# the positive reward clip hides every learning signal).
# Gait (docs/training.md, "Flat ground"): the feet-air-time scale is raised to 10 while the robot
# learns to walk (iterations 451-651). From iteration 2001 the reward is no longer clipped at zero:
# the clip had hidden the air-time penalty of every touch-down, which outweighs a step's positive
# terms. The air-time scale then goes to 25 (iterations 2751-2850), the lin_vel_z penalty from
# -2 to -0.5 (3251-3300: longer trot strides bob the base more), and the air-time scale to 35
# (4251-4350). At 1 m/s the swings grow from 0.27 s to 0.47 s and the air-time term is positive.
name: flat
seed: 1
env:
  terrain:
    file: plane
    curriculum: false
  commands:
    heading_command: false
    ang_vel_yaw_rad_per_s: [-1.0, 1.0]
    resampling_time_s: 4.0
  rewards:
    scales:
      orientation: -5.0
      torques: -2.5e-5
      feet_air_time: 2.0
    max_contact_force_N: 350.0
  domain_rand:
    push_robots: false
ppo:
  init_noise_std: 0.3
reward_schedule:
  - {term: feet_air_time, scale: 10.0, start_iteration: 451, end_iteration: 651}
  - {term: feet_air_time, scale: 25.0, start_iteration: 2751, end_iteration: 2850}
  - {term: lin_vel_z, scale: -0.5, start_iteration: 3251, end_iteration: 3300}
  - {term: feet_air_time, scale: 35.0, start_iteration: 4251, end_iteration: 4350}
only_positive_rewards_until_iteration: 2000
# The committed policy ran 5250 iterations at the quick profile: `make flat` passes
# --set train.max_iterations=5250 (profiles set the budget).
# The committed policies were trained with capsules sampled as spheres and the LU contact solve:
# pinned here so that they stay up to date (docs/simulation.md, "Contact method"). The retraining
# on the new physics removes this pin, and with it trains on segment capsules and the Cholesky
# solve.
sim:
  contact:
    method: {capsules: sampled_spheres, implicit_solve: lu}
