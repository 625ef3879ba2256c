# The paper's comparison (Sec. IV, Tables I-III): each MTAC expert against the generalist PPO
# baseline (legged_gym's curriculum) on 1 x 5 evaluation rows of its terrain, at 50 % and 100 %
# difficulty and 0.75 and 1.75 m/s, by completion rate; and the integrated MTAC controller
# against the generalist and each single expert on the test map. Protocol: docs/evaluation.md.
# Profiles set policy_suffix (their policies are NAME_PROFILE.h5; quick's are NAME.h5) and the
# budget: rows.num_trials (default 15), test_map.num_trials (12), test_map.num_trials_per_band
# (24), trial.time_budget_factor (2).
# Trial k of a cell runs terrain realization (course) k and a start keyed by the cell and k, so
# every policy gets the same trials in every sweep (docs/evaluation.md, "Trials").
name: paper
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}{suffix}.h5"}
  - {name: generalist, label: Generalized PPO, file: "artifacts/policies/generalist{suffix}.h5"}
  - {name: mtac, label: MTAC (integrated), file: "artifacts/policies/high_level{suffix}.h5"}
  - {name: bumpy_expert, label: bumpy expert alone, file: "artifacts/policies/bumpy{suffix}.h5"}
  - {name: stairs_expert, label: stairs expert alone, file: "artifacts/policies/stairs{suffix}.h5"}
  - {name: steps_expert, label: steps expert alone, file: "artifacts/policies/steps{suffix}.h5"}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert, generalist]
  terrain_types: [stairs, bumpy, steps]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5  # held out: train-high trains on test_map.h5
  policies: [mtac, generalist, bumpy_expert, stairs_expert, steps_expert]
  velocities_mps: [1.0, 0.75]
  difficulty_scales: [0.25, 0.5, 0.75]  # the bands of test_map_eval.yaml
  # num_trials_per_band keeps its default (24) so that profiles can change it.
trial:
  lookahead_m: 4.0        # steer toward the centre line 4 m ahead (a blind robot drifts otherwise)
  # The operator's heading gain (yaw-rate command = clip(1.5 x heading error, +-1 rad/s); the
  # policies' own is 0.5): chosen among 0.5, 1.0, 1.5 by the mean lateral offset on validation
  # rows of another terrain seed, not on these rows (docs/findings.md, experiments/diagnosis).
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
