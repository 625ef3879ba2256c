# Validation rows for choosing the evaluation steering (experiments/diagnosis/README.md): the
# evaluation rows with another terrain seed, never used for reported results.
# Evaluation rows (paper Sec. IV.A): for each terrain type and difficulty scale s, a 1 x 5 row whose
# k-th section has difficulty s * k / 5; the robot starts 2 m before section 1 and succeeds when it
# crosses the finish line after section 5. Realizations differ in their random bumps and blocks;
# trial k of a cell runs realization k, so the 30 trials per cell of the paper-scale sweep each
# have their own terrain (docs/evaluation.md, "Trials").
seed: 8
layout: eval_rows
raster:
  border_size_m: 5.0
eval_rows:
  types:
    - {name: stairs, family: stairs_pyramid}
    - {name: bumpy, family: bumps}
    - {name: steps, family: discrete_obstacles}
  difficulty_scales: [0.5, 1.0]
  num_sections: 5
  num_realizations: 15
  start_margin_m: 2.0
family_params:
  bumps:
    max_height_m: {base: 0.02, per_difficulty: 0.08}
