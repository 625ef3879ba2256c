# Experiment "paper_scale", bumpy rows (Table II's cells): the quick and paper-profile bumpy
# experts and generalists, with the protocol of configs/sweeps/paper.yaml. Policies missing here
# are trained by `make expert-bumpy expert-generalist PROFILE=paper`.
name: paper_scale_bumpy
seed: 1
policies:
  - {name: bumpy_quick, label: bumpy expert (quick), file: artifacts/policies/bumpy.h5}
  - {name: bumpy_paper, label: bumpy expert (paper), file: artifacts/policies/bumpy_paper.h5}
  - {name: generalist_quick, label: generalist (quick), file: artifacts/policies/generalist.h5}
  - {name: generalist_paper, label: generalist (paper), file: artifacts/policies/generalist_paper.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [bumpy_quick, bumpy_paper, generalist_quick, generalist_paper]
  terrain_types: [bumpy]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: []
trial:
  lookahead_m: 4.0
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
