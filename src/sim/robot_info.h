#pragma once
// `mtac robot-info --urdf FILE`: prints the merged body tree, the joints, the DOF order, the total
// mass, the zero-pose foot positions and the standing height at the default pose.

#include <filesystem>
#include <ostream>

#include "sim/robot_model.h"

namespace mtac::sim {

// Lowest sole point (foot sphere bottom) below the base origin at the given joint angles (body
// order) with the base level, m (positive when the sole is below the base).
double CalcSoleDepth(const RobotModel& model, const std::vector<double>& joint_pos_rad);

// Loads `urdf` and prints the report to `out`: with the default sim config's DOF order and feet
// when they fit the URDF, else with the URDF's joint order and the sphere links named "*FOOT*"
// (and a note saying so). Returns 0; throws mtac::Error for a missing or malformed URDF.
int RunRobotInfo(const std::filesystem::path& urdf, std::ostream& out);
void PrintRobotInfo(const RobotModel& model, std::ostream& out);

}  // namespace mtac::sim
