#pragma once
// Configuration of the quadruped simulator (YAML section `sim`). Field names are the YAML keys;
// the field lists (Visit) are in sim_config.h, which needs C++20. This header is plain C++17 so
// that the translation units including Simbody 3.7 (whose index types break C++20's rewritten
// comparisons) can read the parameters. Defaults reproduce the previous work (legged_gym ANYmal C
// rough, docs/previous_work.md, sections 2 and 6) with the coupled implicit contact of
// docs/simulation.md.

#include <string>
#include <vector>

namespace mtac::sim {

// How contact is computed (section contact.method, added with segment capsules and the Cholesky
// solve). A config stored in an artifact made before it leaves the section out and means
// Legacy(): capsules sampled as spheres, the refactorising LU solve (docs/simulation.md).
struct ContactMethodConfig {
  // "segment": every capsule collides as a capsule, closest points between its segment and the
  // terrain, contacts along its whole length; "sampled_spheres": spheres at most
  // contact.capsule_sample_spacing_m apart (mtac before true capsules).
  std::string capsules = "segment";
  // "cholesky": the symmetric positive definite form of the implicit solve, a Cholesky
  // factorisation of the active points in each round, and the contact operator's M^-1 J^T from a
  // factorised mass matrix; "lu": the same equations refactorised with a pivoted LU over all
  // points in every round (implicit_contact.h), M^-1 J^T by one Simbody M^-1 solve per column.
  std::string implicit_solve = "cholesky";
  static ContactMethodConfig Legacy() {
    ContactMethodConfig m;
    m.capsules = "sampled_spheres";
    m.implicit_solve = "lu";
    return m;
  }
  bool operator==(const ContactMethodConfig& o) const {
    return capsules == o.capsules && implicit_solve == o.implicit_solve;
  }
  template <class V>
  void Visit(V& v);  // field list, defined in sim_config.h
};

// Compliant contact against the terrain (terrain_surface.h), solved implicitly
// (implicit_contact.h).
struct ContactConfig {
  double stiffness_N_per_m = 1.5e5;       // normal spring k per contact point
  double damping_Ns_per_m = 1.5e3;        // normal damping c per contact point
  double friction_smoothing_mps = 0.001;  // creep speed v_eps below which friction is viscous
  double friction = 1.0;                  // default Coulomb coefficient mu (per robot overridable)
  // "implicit": the coupled solve of implicit_contact.h; "explicit": forces from the velocities
  // at the step start (stable only for small dt_s; the accuracy reference of docs/simulation.md).
  std::string solver = "implicit";
  int friction_passes = 3;         // re-solves that refresh stick slopes from F_n
  int delassus_refresh_steps = 4;  // rebuild A = J M^-1 J^T every this many physics steps
  // ... and sooner once a joint or the base may have turned this far since (rate x age x dt).
  double delassus_max_rotation_rad = 0.1;
  // With method.capsules "sampled_spheres": capsules are sampled as spheres at most this far apart.
  double capsule_sample_spacing_m = 0.1;
  // The surface the spheres touch (terrain_surface.h): "trimesh", the previous work's
  // slope-corrected triangle mesh with vertical risers, or "bilinear", the bilinear heightfield
  // under each sphere's centre (the ablation).
  std::string terrain_surface = "trimesh";
  double trimesh_slope_threshold = 0.75;  // legged_gym's slope_treshold: steeper jumps become walls
  ContactMethodConfig method;
  template <class V>
  void Visit(V& v);  // field list, defined in sim_config.h
};

// How the joints are driven (section actuator, docs/simulation.md, "Actuator"). Left out of a
// stored config when it is the PD: the policies trained before the section keep their PD.
struct ActuatorConfig {
  // "pd": the ideal PD tau = clip(kp (q* - q) - kd qd, +-torque_limit_Nm); "network": legged_gym's
  // LSTM model of the series-elastic drive (actuator_network.h), unclipped as legged_gym applies
  // it. Both keep joint_speed_limit_rad_per_s.
  std::string model = "pd";
  // The network's weights (scripts/export_actuator_network.py), relative to the working directory.
  std::string network_file = "configs/robots/anydrive_v3_lstm.yaml";
  bool operator==(const ActuatorConfig& o) const {
    return model == o.model && network_file == o.network_file;
  }
  template <class V>
  void Visit(V& v);  // field list, defined in sim_config.h
};

struct SimConfig {
  std::string urdf = "configs/robots/anymal_c.urdf";  // robot description
  double dt_s = 0.005;                                // physics step
  int decimation = 4;                                 // physics steps per control step (50 Hz)
  double gravity_mps2 = 9.81;                         // along -z of the world frame G
  // DOF order of actions, observations and logs (docs/previous_work.md, section 6.1: LF, LH, RF,
  // RH x HAA, HFE, KFE).
  std::vector<std::string> joint_names = {"LF_HAA", "LF_HFE", "LF_KFE", "LH_HAA",
                                          "LH_HFE", "LH_KFE", "RF_HAA", "RF_HFE",
                                          "RF_KFE", "RH_HAA", "RH_HFE", "RH_KFE"};
  // URDF links carrying the foot spheres, in foot order.
  std::vector<std::string> foot_links = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};
  // Default joint angles in joint_names order, rad.
  std::vector<double> default_joint_pos_rad = {0.0, 0.4, -0.8, 0.0, -0.4, 0.8,
                                               0.0, 0.4, -0.8, 0.0, -0.4, 0.8};
  double action_scale = 0.5;                  // q* = q_default + action_scale * a
  double kp_Nm_per_rad = 80.0;                // PD stiffness
  double kd_Nms_per_rad = 2.0;                // PD damping
  double torque_limit_Nm = 80.0;              // |tau| clip
  double joint_speed_limit_rad_per_s = 20.0;  // no torque pushing a joint faster than this
  ActuatorConfig actuator;
  // Added base masses are quantised to this step (mass is Simbody topology: one System per value).
  double added_mass_step_kg = 1.0;
  ContactConfig contact;

  template <class V>
  void Visit(V& v);  // field list, defined in sim_config.h
  // Cross-field checks; empty when valid.
  std::string Validate() const;
};

}  // namespace mtac::sim
