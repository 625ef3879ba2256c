# Experiment "high_level_observation": the quick MTAC controller with each observation set
# ("paper": the committed high_level.h5; compact_15; paper_history) on the held-out test map and
# its difficulty bands, beside the generalist. The protocol of configs/sweeps/paper.yaml.
name: high_level_observation
seed: 1
policies:
  - {name: mtac_paper, label: "MTAC (paper observation)", file: artifacts/policies/high_level.h5}
  - {name: mtac_compact_15, label: "MTAC (compact_15)", file: artifacts/policies/high_level_compact_15.h5}
  - {name: mtac_history, label: "MTAC (paper_history)", file: artifacts/policies/high_level_paper_history.h5}
  - {name: generalist, label: Generalized PPO, file: artifacts/policies/generalist.h5}
rows:
  policies: []
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: [mtac_paper, mtac_compact_15, mtac_history, generalist]
  velocities_mps: [1.0, 0.75]
  difficulty_scales: [0.25, 0.5, 0.75]
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
