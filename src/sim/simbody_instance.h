#pragma once
// One Simbody MultibodySystem for a RobotModel (with a given added base mass) and one State that
// the physics step loads each robot's q and u into. A System must never be realised from two
// threads at once (simbody_lessons 5), so each worker thread owns its own instances; every
// instance of the same model and added mass computes bit-identical results.

#include <memory>
#include <vector>

#include <Simbody.h>

#include "sim/robot_model.h"

namespace mtac::sim {

struct SimbodyInstance {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody> mobod;  // per model body (mobod[b] for body b)
  SimTK::State state;
  double added_base_mass_kg = 0.0;
};

// Builds the System: a Free mobilizer for the root, a Pin about each joint axis, merged mass
// properties (base plus added_base_mass_kg at the base's centre of mass). Checks that Simbody's
// q and u layout is the one RobotModel documents.
std::unique_ptr<SimbodyInstance> BuildSimbodyInstance(const RobotModel& model,
                                                      double added_base_mass_kg);

SimTK::Vec3 ToSimTK(const Vec3& v);
Vec3 FromSimTK(const SimTK::Vec3& v);

}  // namespace mtac::sim
