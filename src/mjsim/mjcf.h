#pragma once
// The robot as MuJoCo's MJCF, generated from mtac's RobotModel, so that MuJoCo simulates the
// same robot as Simbody (docs/simulation.md, "MuJoCo"): the merged bodies with their masses,
// centres of mass and full inertias; each revolute joint as a hinge at the child body's origin
// (mtac's child frame is the joint frame) with its axis; the collision shapes (foot spheres,
// capsules) colliding with the terrain only (no self-collision, as in mtac); one torque motor per
// joint without gear, limited to +-torque_limit_Nm; the physics step dt_s, gravity, and MuJoCo's
// semi-implicit Euler integrator, with the elliptic friction cone and impratio 100 (as MuJoCo
// Menagerie's ANYmal C scene: with the default pyramidal cone and impratio 1 the standing robot's
// feet creep apart under the legs' sustained tangential load and the base sinks 34 mm in 2 s;
// with these it stands within 0.5 mm of the Simbody height, tests/mjsim); and the contact time
// constant at 2 dt_s (solref), as stiff as MuJoCo allows, near Simbody's contact stiffness. Joints
// and motors are in body order (MuJoCo's tree order); MujocoModel maps mtac's DOF order onto them.

#include <string>

#include "sim/robot_model.h"

namespace mtac::mjsim {

struct MjcfOptions {
  bool ground_plane = false;  // a z = 0 plane, for tests
  double friction = 1.0;      // sliding friction of every geom (MuJoCo takes the larger of a pair)
  std::string terrain_xml;    // extra <worldbody> content (the terrain's geoms)
  std::string asset_xml;      // extra <asset> content (height fields)
  // Capsules as the model's sampled spheres (its contact points of each capsule, which the model
  // must have: contact.method.capsules "sampled_spheres") instead of MuJoCo's true capsules: the
  // stall attribution's "MuJoCo with sampled spheres" (docs/findings.md).
  bool sampled_spheres = false;
};

std::string MakeMjcf(const sim::RobotModel& model, const MjcfOptions& options = {});

// The version of the MuJoCo model mtac builds (this MJCF, the terrain windows, the state
// mapping): raised whenever a change moves MuJoCo's results. 2: contact time constant 2 dt.
inline constexpr int kMujocoModelVersion = 2;
// "mujoco 2.2.2, mtac model 2": what an artifact simulated in MuJoCo records beside its math
// libraries (its fingerprint), so that a new MuJoCo or model re-runs the stage.
std::string MujocoIdentity();

}  // namespace mtac::mjsim
