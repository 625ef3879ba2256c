#pragma once
// The physics engines by name (`trial.engine` in a sweep, `mtac play --engine`, `mtac bench sim
// --mujoco`; docs/simulation.md): the one place that turns a name into the physics that steps a
// robot batch, and into the engine's identity for an artifact's provenance.

#include <string>

#include "mjsim/mujoco_physics.h"
#include "sim/external_physics.h"

namespace mtac::mjsim {

enum class Engine { kSimbody, kMujoco };

// "simbody" or "mujoco"; anything else is an mtac::Error "<where>: expected engine simbody or
// mujoco, got '<name>'".
Engine ParseEngine(const std::string& name, const std::string& where);

// The factory of `engine`: empty for Simbody (the batch's own step), MujocoPhysics with `options`
// for MuJoCo.
sim::ExternalPhysicsFactory PhysicsFactory(Engine engine, const MujocoPhysicsOptions& options = {});

// What the engine adds to an artifact's math_environment: nothing for Simbody (the math
// libraries are stamped for every simulating stage), MuJoCo's version and mtac's MuJoCo model
// version for MuJoCo.
std::string EngineIdentity(Engine engine);

}  // namespace mtac::mjsim
