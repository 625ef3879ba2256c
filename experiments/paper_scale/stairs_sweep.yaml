# Experiment "paper_scale": does the paper's training budget close the stairs gap? The quick and
# paper-profile stairs experts and generalists on the stairs evaluation rows (Table I's cells), with
# the protocol of configs/sweeps/paper.yaml. Policies missing here are trained by
# `make expert-stairs expert-generalist PROFILE=paper`.
name: paper_scale_stairs
seed: 1
policies:
  - {name: stairs_quick, label: stairs expert (quick), file: artifacts/policies/stairs.h5}
  - {name: stairs_paper, label: stairs expert (paper), file: artifacts/policies/stairs_paper.h5}
  - {name: generalist_quick, label: generalist (quick), file: artifacts/policies/generalist.h5}
  - {name: generalist_paper, label: generalist (paper), file: artifacts/policies/generalist_paper.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [stairs_quick, stairs_paper, generalist_quick, generalist_paper]
  terrain_types: [stairs]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: []
trial:
  lookahead_m: 4.0
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
