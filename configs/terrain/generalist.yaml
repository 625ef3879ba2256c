# The generalist baseline's curriculum, as legged_gym (Rudin et al. 2021) trains ANYmal C rough:
# 10 rows x 20 columns, terrain proportions [0.1, 0.1, 0.35, 0.25, 0.2] over smooth slope
# (half pits, half pyramids), rough slope, stairs up (pits), stairs down (pyramids), discrete.
seed: 1
layout: curriculum
curriculum:
  num_cols: 20   # num_rows keeps its default (10)
  families:
    - {family: slope_pit, proportion: 0.05}
    - {family: slope_pyramid, proportion: 0.05}
    - {family: rough_slope, proportion: 0.1}
    - {family: stairs_pit, proportion: 0.35}
    - {family: stairs_pyramid, proportion: 0.25}
    - {family: discrete_obstacles, proportion: 0.2}
