#pragma once
// Reads a URDF file (urdfdom) into a RobotDescription: the root link becomes a free-floating
// base, revolute and continuous joints become pins, fixed joints merge their child link into the
// parent body (mass, centre of mass and inertia combined), spheres and cylinders are kept as
// collision shapes (cylinders as capsules), meshes and boxes are ignored for contact. Prismatic,
// planar and floating joints are rejected. Errors are one-line mtac::Error naming the file.

#include <filesystem>

#include "sim/robot_description.h"

namespace mtac::sim {

RobotDescription LoadUrdf(const std::filesystem::path& path);
// The same from URDF text; `source` names it in errors.
RobotDescription ParseUrdf(const std::string& xml, const std::string& source);

}  // namespace mtac::sim
