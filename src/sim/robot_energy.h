#pragma once
// Whole-robot kinetic energy, potential energy and momenta from q and u, computed with mtac's own
// kinematics (robot_model.h), independently of Simbody: the invariants the conservation tests and
// docs/simulation.md check the integrator against.

#include "sim/robot_data.h"

namespace mtac::sim {

struct RobotMomentum {
  double kinetic_energy_J = 0.0;
  double potential_energy_J = 0.0;            // m g z of every body's centre of mass
  Vec3 p_GCm_G = Vec3::Zero();                // whole-robot centre of mass, m
  Vec3 linear_momentum_G = Vec3::Zero();      // kg m/s
  Vec3 angular_momentum_Cm_G = Vec3::Zero();  // about the whole-robot centre of mass, kg m^2/s
};

// Uses the merged body masses (no added base mass) and config.gravity_mps2.
RobotMomentum CalcRobotMomentum(const RobotModel& model, const RobotData& data);

}  // namespace mtac::sim
