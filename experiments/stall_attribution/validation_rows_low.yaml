# Validation rows at low difficulty for the stall attribution (README.md here): stairs rows of
# another terrain seed than the evaluation rows (8, as experiments/diagnosis/eval_rows_validation.yaml),
# at difficulty scales 0.2 and 0.4 (risers up to 0.086 and 0.122 m), 30 realizations. Never used for
# reported results.
#   mtac terrain --config experiments/stall_attribution/validation_rows_low.yaml --out artifacts/terrain/eval_rows_validation_low.h5
seed: 8
layout: eval_rows
raster:
  border_size_m: 5.0
eval_rows:
  types:
    - {name: stairs, family: stairs_pyramid}
  difficulty_scales: [0.2, 0.4]
  num_sections: 5
  num_realizations: 30
  start_margin_m: 2.0
