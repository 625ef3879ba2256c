# The MTAC high-level controller (paper Sec. III.B, Algorithms 1 and 2; docs/high_level.md):
# a policy over the three frozen terrain experts that picks, from proprioception, which expert
# drives the legs and for how long. Profiles set the budget (section train_high).
name: high_level
seed: 1
experts:
  - artifacts/policies/bumpy.h5
  - artifacts/policies/stairs.h5
  - artifacts/policies/steps.h5
controller:
  selector: argmax       # the paper: continuous confidences, the highest runs
  observation: paper     # joint positions and velocities, base twist, orientation, command
  height_samples: false  # ablation: terrain heights around the base
  d_min_s: 0.2
  d_max_s: 1.0
episodes:
  episode_length_s: 25.0          # Algorithm 2's limit
  command_speeds_mps: [0.75, 1.0]  # forward, toward the goal, heading held along +x
  goal_distance_m: 16.0            # two 8 m sections of the test map
  tile_difficulty_range: [0.0, 0.8]
  terrain_files:
    - artifacts/terrain/test_map.h5    # the integrated test map: courses of mixed sections
    - artifacts/terrain/generalist.h5  # mixed terrain tiles (legged_gym's proportions)
reward:
  progress_per_m: 1.0   # per metre toward the goal line
  tracking_per_s: 0.5   # exp(-|v_cmd - v|^2 / sigma) per second
  tracking_sigma: 0.25
  fall: 5.0             # a fall or leaving the course
  success: 5.0          # crossing the goal line
  time_per_s: 0.0
ppo:
  gamma: 0.998           # per control step (0.905 per second), raised to each decision's duration
  lam: 0.95              # per decision
  init_noise_std: 1.0
  entropy_coef: 0.005
  learning_rate: 3.0e-4
  num_mini_batches: 4
  num_learning_epochs: 5
