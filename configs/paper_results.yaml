# Completion rates (C.R.) reported by the paper, transcribed from Tables I-III of
# /work/shared/paper/mtac_paper.tex ("MTAC: Hierarchical RL-based Multi-gait Terrain-adaptive
# Quadruped Controller", Shah, Tiwari, Bera). Read by `mtac report` (src/eval/paper_results.h);
# rows in the paper's order. The paper's "Stepped" is terrain_type steps; its "Terr. Difficulty"
# 50 % / 100 % is difficulty_scale 0.5 / 1.0; "Vel. (m/s)" is velocity_mps. The paper reports no
# numbers for the integrated test map.
source: "Shah, Tiwari, Bera: MTAC, Tables I (stairs), II (bumpy), III (stepped)"
results:
  # Table I: stair pyramids
  - {table: 1, policy_label: MTAC, terrain_type: stairs, difficulty_scale: 0.5, velocity_mps: 0.75, completion_rate: 1.00}
  - {table: 1, policy_label: Generalized PPO, terrain_type: stairs, difficulty_scale: 0.5, velocity_mps: 0.75, completion_rate: 0.50}
  - {table: 1, policy_label: MTAC, terrain_type: stairs, difficulty_scale: 1.0, velocity_mps: 0.75, completion_rate: 1.00}
  - {table: 1, policy_label: Generalized PPO, terrain_type: stairs, difficulty_scale: 1.0, velocity_mps: 0.75, completion_rate: 0.30}
  - {table: 1, policy_label: MTAC, terrain_type: stairs, difficulty_scale: 0.5, velocity_mps: 1.75, completion_rate: 1.00}
  - {table: 1, policy_label: Generalized PPO, terrain_type: stairs, difficulty_scale: 0.5, velocity_mps: 1.75, completion_rate: 0.25}
  - {table: 1, policy_label: MTAC, terrain_type: stairs, difficulty_scale: 1.0, velocity_mps: 1.75, completion_rate: 0.82}
  - {table: 1, policy_label: Generalized PPO, terrain_type: stairs, difficulty_scale: 1.0, velocity_mps: 1.75, completion_rate: 0.13}
  # Table II: bumpy terrain
  - {table: 2, policy_label: MTAC, terrain_type: bumpy, difficulty_scale: 0.5, velocity_mps: 0.75, completion_rate: 1.00}
  - {table: 2, policy_label: Generalized PPO, terrain_type: bumpy, difficulty_scale: 0.5, velocity_mps: 0.75, completion_rate: 1.00}
  - {table: 2, policy_label: MTAC, terrain_type: bumpy, difficulty_scale: 1.0, velocity_mps: 0.75, completion_rate: 0.92}
  - {table: 2, policy_label: Generalized PPO, terrain_type: bumpy, difficulty_scale: 1.0, velocity_mps: 0.75, completion_rate: 0.91}
  - {table: 2, policy_label: MTAC, terrain_type: bumpy, difficulty_scale: 0.5, velocity_mps: 1.75, completion_rate: 0.75}
  - {table: 2, policy_label: Generalized PPO, terrain_type: bumpy, difficulty_scale: 0.5, velocity_mps: 1.75, completion_rate: 0.79}
  - {table: 2, policy_label: MTAC, terrain_type: bumpy, difficulty_scale: 1.0, velocity_mps: 1.75, completion_rate: 0.34}
  - {table: 2, policy_label: Generalized PPO, terrain_type: bumpy, difficulty_scale: 1.0, velocity_mps: 1.75, completion_rate: 0.13}
  # Table III: stepped terrain
  - {table: 3, policy_label: MTAC, terrain_type: steps, difficulty_scale: 0.5, velocity_mps: 0.75, completion_rate: 0.83}
  - {table: 3, policy_label: Generalized PPO, terrain_type: steps, difficulty_scale: 0.5, velocity_mps: 0.75, completion_rate: 0.41}
  - {table: 3, policy_label: MTAC, terrain_type: steps, difficulty_scale: 1.0, velocity_mps: 0.75, completion_rate: 0.61}
  - {table: 3, policy_label: Generalized PPO, terrain_type: steps, difficulty_scale: 1.0, velocity_mps: 0.75, completion_rate: 0.33}
  - {table: 3, policy_label: MTAC, terrain_type: steps, difficulty_scale: 0.5, velocity_mps: 1.75, completion_rate: 0.75}
  - {table: 3, policy_label: Generalized PPO, terrain_type: steps, difficulty_scale: 0.5, velocity_mps: 1.75, completion_rate: 0.42}
  - {table: 3, policy_label: MTAC, terrain_type: steps, difficulty_scale: 1.0, velocity_mps: 1.75, completion_rate: 0.58}
  - {table: 3, policy_label: Generalized PPO, terrain_type: steps, difficulty_scale: 1.0, velocity_mps: 1.75, completion_rate: 0.34}
