#pragma once
// Shared helpers of the sim tests: terrains built in code and the ANYmal C model.

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "heightfield_test_util.h"
#include "sim/robot_batch.h"
#include "sim/robot_model.h"
#include "sim/urdf_loader.h"
#include "terrain/heightfield.h"

namespace mtac::sim::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(MTAC_SOURCE_DIR) + "/" + relative;
}

using ::mtac::testing::MakeField;

inline terrain::Heightfield FlatField() {
  return MakeField(41, 41, 0.1, [](double, double) { return 0.0; });
}

// A 0.15 m step up at x = 1.0 on 21 x 21 vertices at 0.1 m: on the trimesh, vertex 9 (x = 0.9)
// moves onto x = 1.0, so the riser is a vertical wall there.
inline terrain::Heightfield StepField() {
  terrain::Heightfield f;
  f.nx = f.ny = 21;
  f.cell_size_m = 0.1;
  f.height_m.assign(21 * 21, 0.0f);
  for (int ix = 10; ix < 21; ++ix)
    for (int iy = 0; iy < 21; ++iy) f.at(ix, iy) = 0.15f;
  return f;
}

inline std::shared_ptr<const RobotModel> AnymalModel(SimConfig config = {}) {
  config.urdf = SourcePath("configs/robots/anymal_c.urdf");
  return std::make_shared<const RobotModel>(LoadRobotModel(config));
}

inline double SumFootFz(const RobotData& d) {
  double fz = 0.0;
  for (const auto& f : d.foot_contact_force_G) fz += f.z();
  return fz;
}

}  // namespace mtac::sim::test
