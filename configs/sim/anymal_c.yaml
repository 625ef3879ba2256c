# Simulator section for ANYmal C (src/sim/sim_params.h documents every key). These are the
# built-in defaults, spelled out: legged_gym's ANYmal C rough settings with mtac's implicit contact.
urdf: configs/robots/anymal_c.urdf
dt_s: 0.005
decimation: 4
gravity_mps2: 9.81
joint_names: [LF_HAA, LF_HFE, LF_KFE, LH_HAA, LH_HFE, LH_KFE, RF_HAA, RF_HFE, RF_KFE, RH_HAA, RH_HFE, RH_KFE]
foot_links: [LF_FOOT, LH_FOOT, RF_FOOT, RH_FOOT]
default_joint_pos_rad: [0.0, 0.4, -0.8, 0.0, -0.4, 0.8, 0.0, 0.4, -0.8, 0.0, -0.4, 0.8]
action_scale: 0.5
kp_Nm_per_rad: 80
kd_Nms_per_rad: 2
torque_limit_Nm: 80
joint_speed_limit_rad_per_s: 20
added_mass_step_kg: 1.0
contact:
  stiffness_N_per_m: 1.5e5
  damping_Ns_per_m: 1.5e3
  friction_smoothing_mps: 0.001
  friction: 1.0
  solver: implicit
  friction_passes: 3
  delassus_refresh_steps: 4
  delassus_max_rotation_rad: 0.1
  capsule_sample_spacing_m: 0.1
  # legged_gym's collision mesh: jumps steeper than the slope threshold become vertical walls
  # (docs/simulation.md, "Terrain surface"); "bilinear" is the ablation.
  terrain_surface: trimesh
  trimesh_slope_threshold: 0.75
  # Capsules collide as capsules ("sampled_spheres": spheres capsule_sample_spacing_m apart),
  # and the implicit contact solve is the Cholesky form ("lu": the refactorising reference);
  # docs/simulation.md, "Contact method".
  method:
    capsules: segment
    implicit_solve: cholesky
