# Diagnosis (issue "a decisive comparison", part 1): the paper-scale stairs expert against the
# generalist on the stairs rows, both trained on the bilinear surface (kept as *_paper_bilinear.h5),
# with 30 independent trials per cell (one terrain realization each) and the evaluate v4
# protocol, so the paired sign test can say whether the 2026-12-14 difference (0 of 15 at 1.75 m/s
# against 13 of 15, on 3 realizations) survives the heading gain and independent trials.
name: stairs_rows
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}_paper_bilinear.h5"}
  - {name: generalist, label: Generalized PPO, file: "artifacts/policies/generalist_paper_bilinear.h5"}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert, generalist]
  terrain_types: [stairs]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
  num_trials: 30
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 4
