# Diagnosis: one stair pyramid per row (no junction between two sections), 30 realizations at
# difficulty 0.3 and 0.5, to tell the troughs between sections from the stairs themselves
# (docs/findings.md, "the troughs between sections"). Never used for reported results.
seed: 9
layout: eval_rows
raster:
  border_size_m: 5.0
eval_rows:
  types:
    - {name: stairs, family: stairs_pyramid}
  difficulty_scales: [0.3, 0.5]
  num_sections: 1
  num_realizations: 30
  start_margin_m: 2.0
