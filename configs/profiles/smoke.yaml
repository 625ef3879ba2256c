# Profile "smoke": the smallest settings that exercise every stage end to end in seconds (tests,
# `make all-experiments PROFILE=smoke`). One section per stage; a stage reads only its own.
terrain:
  raster:
    border_size_m: 3.0
  curriculum:
    num_rows: 2
    num_cols: 2
  eval_rows:
    num_sections: 2
    num_realizations: 1
  test_map:
    num_maps: 1
    num_sections: 2
