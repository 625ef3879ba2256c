#pragma once
// The joint drive law shared by the engines (Simbody's physics_step.cc, MuJoCo's drive_torque.h)
// and the environment's torque readings: per joint and physics step, the PD or the actuator network
// (sim.actuator.model, docs/simulation.md "Actuator"), then no torque that pushes a joint further
// past the speed limit. Plain C++17.

#include <algorithm>

#include "sim/robot_model.h"

namespace mtac::sim {

// The torque in N m of one joint with target q* = target_rad at (q, qd). With the actuator
// network, `network_state` is the joint's LSTM state (ActuatorNetwork::kStateSize values), which
// this advances by one physics step; with the PD it is ignored and may be null.
inline double JointDriveTorque(const RobotModel& model, double target_rad, double q, double qd,
                               double* network_state) {
  const SimConfig& cfg = model.config;
  double tau;
  if (model.actuator_network) {
    tau = model.actuator_network->Step(target_rad - q, qd, network_state);
  } else {
    tau = std::clamp(cfg.kp_Nm_per_rad * (target_rad - q) - cfg.kd_Nms_per_rad * qd,
                     -cfg.torque_limit_Nm, cfg.torque_limit_Nm);
  }
  const double vmax = cfg.joint_speed_limit_rad_per_s;
  if ((qd > vmax && tau > 0.0) || (qd < -vmax && tau < 0.0)) tau = 0.0;  // speed limit
  return tau;
}

// The LSTM state of joint j (body order) in a robot's actuator_state, or null with the PD.
inline double* JointNetworkState(std::vector<double>& actuator_state, int joint) {
  return actuator_state.empty() ? nullptr
                                : actuator_state.data() + joint * ActuatorNetwork::kStateSize;
}

}  // namespace mtac::sim
