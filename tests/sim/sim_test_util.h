#pragma once
// Shared helpers of the sim tests: terrains built in code and the ANYmal C model.

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "sim/robot_batch.h"
#include "sim/robot_model.h"
#include "sim/urdf_loader.h"
#include "terrain/heightfield.h"

namespace mtac::sim::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(MTAC_SOURCE_DIR) + "/" + relative;
}

// A heightfield of nx x ny vertices at `cell_m` spacing centred on the origin, z = height(x, y).
inline terrain::Heightfield MakeField(int nx, int ny, double cell_m,
                                      const std::function<double(double, double)>& height) {
  terrain::Heightfield f;
  f.nx = nx;
  f.ny = ny;
  f.cell_size_m = cell_m;
  f.origin_x_m = -0.5 * (nx - 1) * cell_m;
  f.origin_y_m = -0.5 * (ny - 1) * cell_m;
  f.height_m.resize(static_cast<size_t>(nx) * ny);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      f.at(ix, iy) =
          static_cast<float>(height(f.origin_x_m + ix * cell_m, f.origin_y_m + iy * cell_m));
  return f;
}

inline terrain::Heightfield FlatField() {
  return MakeField(41, 41, 0.1, [](double, double) { return 0.0; });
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
