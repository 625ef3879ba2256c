#include "sim/sim_params.h"

namespace mtac::sim {

std::string SimConfig::Validate() const {
  if (default_joint_pos_rad.size() != joint_names.size())
    return "default_joint_pos_rad: expected " + std::to_string(joint_names.size()) +
           " values (one per joint_names entry), got " +
           std::to_string(default_joint_pos_rad.size());
  if (contact.solver != "implicit" && contact.solver != "explicit")
    return "contact.solver: expected one of {implicit, explicit}, got " + contact.solver;
  if (contact.method.capsules == "segment" && contact.terrain_surface != "trimesh")
    return "contact.method.capsules: segment capsules collide with the trimesh surface only; "
           "with contact.terrain_surface " +
           contact.terrain_surface + " set contact.method.capsules: sampled_spheres";
  return "";
}

}  // namespace mtac::sim
