# Stall attribution (README.md here), part 1: the stuck-heavy cells of reports/paper_scale/, the
# paper-scale experts and generalist on 50 % stairs and 50 % steps at 0.75 m/s, 30 trials each,
# with the paper-scale sweep's seed, trials and operator (configs/sweeps/paper_scale.yaml), so
# that with each policy's own contact method the cells reproduce the committed report's. The
# contact method and engine are set per run (run.sh): trial.contact_method.capsules and
# trial.engine.
name: stall_attribution_rows
seed: 1
policies:
  - {name: expert, label: MTAC, file: "artifacts/policies/{terrain}_paper.h5"}
  - {name: generalist, label: Generalized PPO, file: artifacts/policies/generalist_paper.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert, generalist]
  num_trials: 30
  terrain_types: [stairs, steps]
  difficulty_scales: [0.5]
  velocities_mps: [0.75]
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
