# Diagnosis (issue "a decisive comparison", part 1): why the paper-scale stairs expert trained on
# the bilinear surface left the 50 % stairs row at 1.75 m/s in all 15 trials while the generalist
# finished 13. Both policies (kept as *_paper_bilinear.h5) on their own surface, with their
# rollouts, under the standard steering; experiments/diagnosis/README.md reads the yaw, the
# yaw-rate command and the measured yaw rate out of the rollouts.
name: steering_175
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}_paper_bilinear.h5"}
  - {name: generalist, label: Generalized PPO, file: "artifacts/policies/generalist_paper_bilinear.h5"}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert, generalist]
  terrain_types: [stairs]
  difficulty_scales: [0.5]
  velocities_mps: [0.75, 1.75]
  num_trials: 15
trial:
  lookahead_m: 4.0
  start_jitter_y_m: 0.25
  rollout_stride_steps: 1
