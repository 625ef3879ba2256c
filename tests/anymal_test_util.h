#pragma once
// The project's ANYmal C with the default sim config, for the tests of modules from sim up.

#include <memory>
#include <string>

#include "sim/robot_model.h"

namespace mtac::testing {

inline std::shared_ptr<const sim::RobotModel> AnymalModel() {
  sim::SimConfig config;
  config.urdf = std::string(MTAC_SOURCE_DIR) + "/configs/robots/anymal_c.urdf";
  return std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config));
}

}  // namespace mtac::testing
