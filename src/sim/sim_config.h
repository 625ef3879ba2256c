#pragma once
// Field lists of the simulator configuration (sim_params.h) for strict YAML loading and writing.

#include "core/config.h"
#include "sim/sim_params.h"

namespace mtac::sim {

template <class V>
void ContactMethodConfig::Visit(V& v) {
  v("capsules", capsules, config::Check::OneOf({"segment", "sampled_spheres"}));
  v("implicit_solve", implicit_solve, config::Check::OneOf({"cholesky", "lu"}));
}

template <class V>
void ContactConfig::Visit(V& v) {
  v("stiffness_N_per_m", stiffness_N_per_m, config::Check::Positive());
  v("damping_Ns_per_m", damping_Ns_per_m, config::Check::NonNegative());
  v("friction_smoothing_mps", friction_smoothing_mps, config::Check::Positive());
  v("friction", friction, config::Check::NonNegative());
  v("solver", solver, config::Check::OneOf({"implicit", "explicit"}));
  v("friction_passes", friction_passes, config::Check::Range(1, 20));
  v("delassus_refresh_steps", delassus_refresh_steps, config::Check::Range(1, 1000));
  v("delassus_max_rotation_rad", delassus_max_rotation_rad, config::Check::Positive());
  v("capsule_sample_spacing_m", capsule_sample_spacing_m, config::Check::Positive());
  v("terrain_surface", terrain_surface, config::Check::OneOf({"trimesh", "bilinear"}));
  v("trimesh_slope_threshold", trimesh_slope_threshold, config::Check::Positive());
  // A newer section with new defaults: artifacts without it keep Legacy() (sampled spheres, LU).
  v("method", method, config::Check::OmittedAtDefault());
}

template <class V>
void ActuatorConfig::Visit(V& v) {
  v("model", model, config::Check::OneOf({"pd", "network"}));
  v("network_file", network_file);
}

template <class V>
void SimConfig::Visit(V& v) {
  v("urdf", urdf);
  v("dt_s", dt_s, config::Check::Range(1e-5, 0.02));
  v("decimation", decimation, config::Check::Range(1, 1000));
  v("gravity_mps2", gravity_mps2, config::Check::NonNegative());
  v("joint_names", joint_names);
  v("foot_links", foot_links);
  v("default_joint_pos_rad", default_joint_pos_rad);
  v("action_scale", action_scale, config::Check::NonNegative());
  v("kp_Nm_per_rad", kp_Nm_per_rad, config::Check::NonNegative());
  v("kd_Nms_per_rad", kd_Nms_per_rad, config::Check::NonNegative());
  v("torque_limit_Nm", torque_limit_Nm, config::Check::Positive());
  v("joint_speed_limit_rad_per_s", joint_speed_limit_rad_per_s, config::Check::Positive());
  // Added after the policies trained with the PD: left out when it is the PD (its default).
  v("actuator", actuator, config::Check::OmittedAtDefault());
  v("added_mass_step_kg", added_mass_step_kg, config::Check::Positive());
  v("contact", contact);
}

}  // namespace mtac::sim
