# The bumpy expert's curriculum (paper Sec. III.C "Bumpy Terrain"): 10 x 10 tiles of random bumps
# whose height range grows with difficulty (row / 10). The authors' release used legged_gym's
# rough slope instead (pyramid slope 0.4 d plus fixed +-5 cm bumps): set family to rough_slope.
seed: 1
layout: curriculum
curriculum:
  # num_rows and num_cols keep their defaults (10 x 10) so that profiles can change them.
  families:
    - {family: bumps, proportion: 1.0}
family_params:
  bumps:
    max_height_m: {base: 0.02, per_difficulty: 0.08}   # +-2 cm at d = 0 to +-9.2 cm at d = 0.9
