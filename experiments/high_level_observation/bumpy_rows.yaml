# Why the MTAC controller never selects the bumpy expert: the quick bumpy and stairs experts on the
# bumpy rows at the test map's speeds (experiments/high_level_observation/README.md).
name: bumpy_rows
seed: 1
policies:
  - {name: bumpy_expert, label: bumpy expert, file: artifacts/policies/bumpy.h5}
  - {name: stairs_expert, label: stairs expert, file: artifacts/policies/stairs.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [bumpy_expert, stairs_expert]
  terrain_types: [bumpy]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.0]
  num_trials: 30
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 4
