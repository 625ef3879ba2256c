# The stairs expert's curriculum (paper: "Stair pits and pyramids"): 10 x 10 tiles, half stair
# pyramids (centre high) and half stair pits (centre low); step height 0.05 + 0.18 d, tread 0.31 m
# (0.30 m after pixel truncation), 3 m platform.
seed: 1
layout: curriculum
curriculum:
  # num_rows and num_cols keep their defaults (10 x 10) so that profiles can change them.
  families:
    - {family: stairs_pyramid, proportion: 0.5}
    - {family: stairs_pit, proportion: 0.5}
