# Experiment "trimesh_contact": the stairs rows at 0.05 m cells (eval_rows_fine.yaml), the same
# policies as sweep.yaml. With vertical walls the contact, and so the result, should not depend on
# the cell size; on the bilinear surface the ramps halve in width.
name: trimesh_contact_fine
seed: 1
policies:
  - {name: expert, label: expert (trimesh), file: "artifacts/policies/{terrain}.h5"}
  - {name: generalist, label: generalist (trimesh), file: artifacts/policies/generalist.h5}
  - {name: expert_bilinear, label: expert (bilinear), file: "artifacts/policies/{terrain}_bilinear.h5"}
  - {name: generalist_bilinear, label: generalist (bilinear), file: artifacts/policies/generalist_bilinear.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows_fine.h5
  policies: [expert, generalist, expert_bilinear, generalist_bilinear]
  terrain_types: [stairs]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: []
trial:
  lookahead_m: 4.0
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
