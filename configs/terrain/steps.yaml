# The steps expert's curriculum (paper: "Steps"): 10 x 10 tiles of 20 random rectangular blocks of
# 1-2 m, height 0.05 + 0.2 d, 3 m flat platform in the centre.
seed: 1
layout: curriculum
curriculum:
  # num_rows and num_cols keep their defaults (10 x 10) so that profiles can change them.
  families:
    - {family: discrete_obstacles, proportion: 1.0}
