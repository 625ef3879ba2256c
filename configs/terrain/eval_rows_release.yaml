# Evaluation rows of the MTAC authors' release (docs/evaluation.md, "Protocols"): the layout of
# configs/terrain/eval_rows.yaml (the same seed, types, 30 realizations and random streams, so
# realization k of a type has the same block layout in both files) with the release's section
# difficulties: its test row is one row of tiles at d = i / num_cols, i = 0..4, and its stairs
# test halves d. Section k of a row at the paper's scale s (50 % or 100 %) therefore has
# s (k - 1) / 5, and s (k - 1) / 10 on stairs: the 100 % stairs row ends at d = 0.4, risers of
# 0.05 + 0.18 x 0.4 = 0.122 m, where mtac's own 100 % row ends at d = 1.0, 0.23 m.
seed: 7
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
  num_realizations: 30
  start_margin_m: 2.0
  section_difficulty:
    rule: release
    factors:
      - {type: stairs, factor: 0.5}
family_params:
  bumps:
    max_height_m: {base: 0.02, per_difficulty: 0.08}
