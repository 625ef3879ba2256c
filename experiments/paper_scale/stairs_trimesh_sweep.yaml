# The paper-scale campaign's first policy on its own: the trimesh stairs expert (paper profile)
# on the stairs rows, 30 trials per cell, the protocol of configs/sweeps/paper_scale.yaml, until
# the generalist is trained (experiments/paper_scale/README.md).
name: stairs_trimesh
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}_paper.h5"}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert]
  terrain_types: [stairs]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
  num_trials: 30
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
