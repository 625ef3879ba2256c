# Experiment "trimesh_contact", cross-evaluation: the policies trained on the bilinear surface (NAME_bilinear.h5) run on the trimesh surface,
# on the paper's rows (trial.terrain_surface overrides the surface each policy was trained on).
# Tells a harder surface apart from a weaker policy (experiments/trimesh_contact/README.md).
name: trimesh_contact_old_on_trimesh
seed: 1
policies:
  - {name: expert, label: "expert (bilinear-trained, on trimesh)", file: "artifacts/policies/{terrain}_bilinear.h5"}
  - {name: generalist, label: "generalist (bilinear-trained, on trimesh)", file: artifacts/policies/generalist_bilinear.h5}
rows:
  terrain_file: artifacts/terrain/eval_rows.h5
  policies: [expert, generalist]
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
  terrain_surface: trimesh
