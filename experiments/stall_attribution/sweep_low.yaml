# Stall attribution (README.md here), part 2: low stairs rows of the validation terrain seed
# (validation_rows_low.yaml: 20 % and 40 %), at 0.75 m/s, 30 trials per cell: the paper-scale
# stairs expert and generalist (trained with sampled spheres), and the quick stairs experts of
# the physics parity runs, trained with sampled spheres (seeds 1 and 2) and with capsules
# (seed 1). The contact method and engine are set per run (run.sh).
name: stall_attribution_low
seed: 2
policies:
  - {name: stairs_paper, label: stairs expert (paper scale), file: artifacts/policies/stairs_paper.h5}
  - {name: generalist_paper, label: Generalized PPO (paper scale), file: artifacts/policies/generalist_paper.h5}
  - {name: stairs_spheres_1, label: "quick stairs expert, spheres, seed 1", file: artifacts/policies/stairs.h5}
  - {name: stairs_spheres_2, label: "quick stairs expert, spheres, seed 2", file: artifacts/parity/stairs_old_seed2.h5}
  - {name: stairs_capsules_1, label: "quick stairs expert, capsules, seed 1", file: artifacts/parity/stairs_new_seed1.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows_validation_low.h5
  policies: [stairs_paper, generalist_paper, stairs_spheres_1, stairs_spheres_2, stairs_capsules_1]
  num_trials: 30
  terrain_types: [stairs]
  difficulty_scales: [0.2, 0.4]
  velocities_mps: [0.75]
trial:
  lookahead_m: 4.0
  heading_gain: 1.5
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
