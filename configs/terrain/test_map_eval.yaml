# The held-out test map for evaluating the high-level controller: the same layout and families as
# test_map.yaml (which train-high trains on), other random sections (seed). Used by the sweeps.
# Difficulty bands (docs/evaluation.md, "Test map"): 24 more courses at each of the difficulty
# scales 0.25, 0.5 and 0.75, every section of a course at that difficulty, sections drawn from
# the three experts' families and the generalist's others (slopes, rough slopes).
seed: 12
layout: test_map
raster:
  border_size_m: 5.0
test_map:
  num_maps: 4
  num_sections: 6
  families:
    - {family: bumps, proportion: 1.0}
    - {family: stairs_pyramid, proportion: 0.5}
    - {family: stairs_pit, proportion: 0.5}
    - {family: discrete_obstacles, proportion: 1.0}
  difficulty_range: [0.2, 0.8]
  start_margin_m: 2.0
  bands:
    difficulty_scales: [0.25, 0.5, 0.75]
    num_maps: 24
    families:
      - {family: bumps, proportion: 1.0}
      - {family: stairs_pyramid, proportion: 0.5}
      - {family: stairs_pit, proportion: 0.5}
      - {family: discrete_obstacles, proportion: 1.0}
      - {family: slope_pit, proportion: 0.25}
      - {family: slope_pyramid, proportion: 0.25}
      - {family: rough_slope, proportion: 0.5}
family_params:
  bumps:
    max_height_m: {base: 0.02, per_difficulty: 0.08}
