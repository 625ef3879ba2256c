# The trimesh paper-scale stairs expert on single stair pyramids (single_sections.yaml).
name: single_sections
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}_paper.h5"}
rows:
  terrain_file: artifacts/terrain/single_sections.h5
  policies: [expert]
  terrain_types: [stairs]
  difficulty_scales: [0.3, 0.5]
  velocities_mps: [0.75, 1.75]
  num_trials: 30
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
