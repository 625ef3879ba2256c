# The stairs evaluation rows of configs/terrain/eval_rows.yaml rasterised at 0.05 m cells instead of
# 0.1 m: the same stair pyramids (0.30 m treads are 6 cells instead of 3, the same step heights).
# On the bilinear surface a riser is a ramp one cell wide, so these rows halve its width; on the
# trimesh surface a riser is a wall at both cell sizes (experiments/trimesh_contact/README.md).
seed: 7
layout: eval_rows
raster:
  border_size_m: 5.0
  horizontal_scale_m: 0.05
eval_rows:
  types:
    - {name: stairs, family: stairs_pyramid}
  difficulty_scales: [0.5, 1.0]
  num_sections: 5
  num_realizations: 3
  start_margin_m: 2.0
