# Experiment "paper_scale", steps rows (Table III's cells): the quick and paper-profile steps
# experts and generalists, with the protocol of configs/sweeps/paper.yaml. Policies missing here
# are trained by `make expert-steps expert-generalist PROFILE=paper`.
name: paper_scale_steps
seed: 1
policies:
  - {name: steps_quick, label: steps expert (quick), file: artifacts/policies/steps.h5}
  - {name: steps_paper, label: steps expert (paper), file: artifacts/policies/steps_paper.h5}
  - {name: generalist_quick, label: generalist (quick), file: artifacts/policies/generalist.h5}
  - {name: generalist_paper, label: generalist (paper), file: artifacts/policies/generalist_paper.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [steps_quick, steps_paper, generalist_quick, generalist_paper]
  terrain_types: [steps]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: []
trial:
  lookahead_m: 4.0
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
