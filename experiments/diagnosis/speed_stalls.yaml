# Diagnosis: does a faster command carry the paper-scale policies over the troughs between row
# sections, where they stall at 0.75 m/s (docs/findings.md)? 50 % stairs at four speeds, on the
# validation rows (terrain seed 8, not the evaluation rows), sweep seed 2.
#   mtac evaluate --config experiments/diagnosis/speed_stalls.yaml --out artifacts/eval/speed_stalls.h5
name: speed_stalls
seed: 2
policies:
  - {name: stairs_expert, label: stairs expert, file: artifacts/policies/stairs_paper.h5}
  - {name: generalist, label: Generalized PPO, file: artifacts/policies/generalist_paper.h5}
  - {name: mtac, label: MTAC (integrated), file: artifacts/policies/high_level_paper.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows_validation.h5
  policies: [stairs_expert, generalist, mtac]
  terrain_types: [stairs]
  difficulty_scales: [0.5]
  velocities_mps: [0.75, 1.0, 1.25, 1.75]
  num_trials: 15
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 4
