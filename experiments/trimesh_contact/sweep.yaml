# Experiment "trimesh_contact": the quick policies trained on the trimesh surface (vertical risers,
# artifacts/policies/NAME.h5) beside the quick policies trained on the bilinear surface before it
# (artifacts/policies/NAME_bilinear.h5, evaluated on the bilinear surface they were trained on), on
# every evaluation row of the paper's protocol (configs/sweeps/paper.yaml).
name: trimesh_contact
seed: 1
policies:
  - {name: expert, label: expert (trimesh), file: "artifacts/policies/{terrain}.h5"}
  - {name: generalist, label: generalist (trimesh), file: artifacts/policies/generalist.h5}
  - {name: expert_bilinear, label: expert (bilinear), file: "artifacts/policies/{terrain}_bilinear.h5"}
  - {name: generalist_bilinear, label: generalist (bilinear), file: artifacts/policies/generalist_bilinear.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert, generalist, expert_bilinear, generalist_bilinear]
  terrain_types: [stairs, bumpy, steps]
  difficulty_scales: [0.5, 1.0]
  velocities_mps: [0.75, 1.75]
test_map:
  terrain_file: artifacts/terrain/test_map_eval.h5
  policies: []
trial:
  lookahead_m: 4.0
  start_jitter_y_m: 0.25
  rollout_stride_steps: 2
