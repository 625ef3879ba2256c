# The paper-scale rows on the MTAC authors' test rows (docs/evaluation.md, "Protocols"): the
# sweep of configs/sweeps/paper_scale.yaml (the same policies, speeds, 30 trials per cell and
# keyed trials) on artifacts/terrain/eval_rows_release.h5 (configs/terrain/eval_rows_release.yaml:
# section k at s (k - 1) / 5, stairs halved). Rows only: the release has no test map.
# The paper names 10-15 trials per cell; 30 are run, as in mtac's own protocol, for narrower
# intervals (more trials change the interval, not the expected rate).
name: paper_scale_release
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}{suffix}.h5"}
  - {name: generalist, label: Generalized PPO, file: "artifacts/policies/generalist{suffix}.h5"}
  - {name: mtac, label: MTAC (integrated), file: "artifacts/policies/high_level{suffix}.h5"}
rows:
  terrain_file: artifacts/terrain/eval_rows_release.h5
  policies: [expert, generalist, mtac]
  num_trials: 30
  terrain_types: [stairs, bumpy, steps]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: []
trial:
  lookahead_m: 4.0        # as configs/sweeps/paper_scale.yaml
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
