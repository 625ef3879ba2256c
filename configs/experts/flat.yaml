# Flat-ground walking (the milestone of the train-expert issue): legged_gym's ANYmal C flat task
# (facts sections 2-4: flat reward scales, commands resampled every 4 s, yaw-rate commands) on a
# plane, with the initial action std lowered to 0.3 (learning_lessons.md: at 1.0 the positive
# reward clip hides every learning signal).
# Gait: with the feet-air-time scale fixed at legged_gym's 2.0 (or 5.0) the trot kept 0.15 s
# swings in training; raised to 10 while the robot learns to walk (iterations 451-651) and trained
# to 2000 iterations, the swings lengthen to 0.25 s (0.27 s at 1 m/s). docs/training.md,
# "Flat ground".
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
# The committed policy ran 2000 iterations at the quick profile: `make flat` passes
# --set train.max_iterations=2000 (profiles set the budget; the gait kept improving to the end).
