# Flat-ground walking (the milestone of the train-expert issue): legged_gym's ANYmal C flat task
# (facts sections 2-4: flat reward scales, commands resampled every 4 s, yaw-rate commands) on a
# plane, with the initial action std lowered to 0.3 (learning_lessons.md: at 1.0 the positive
# reward clip hides every learning signal).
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
