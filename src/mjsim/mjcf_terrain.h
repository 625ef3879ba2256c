#pragma once
// A terrain patch as a MuJoCo height field (MJCF asset and geom, and the normalised samples to
// write into the compiled model). MuJoCo's height field is piecewise linear between samples, so
// the patch should come from terrain::RasterizeCollisionMesh at a fine spacing: a stair riser of
// the previous work's mesh is then a ramp one fine sample wide (docs/simulation.md, "MuJoCo").

#include <string>
#include <vector>

#include "terrain/heightfield.h"

namespace mtac::mjsim {

struct HeightFieldData {
  std::string name;
  int nrow = 0, ncol = 0;         // MuJoCo's rows run along y, columns along x
  std::vector<float> normalized;  // nrow x ncol, in [0, 1], times the elevation range
};

struct MujocoTerrain {
  std::string asset_xml;      // <hfield .../>
  std::string worldbody_xml;  // <geom type="hfield" .../>
  HeightFieldData data;
};

// `friction`: the geom's sliding friction. The field spans its samples exactly; 1 m of solid
// ground lies below its lowest sample.
MujocoTerrain MakeHeightFieldTerrain(const terrain::Heightfield& field, double friction,
                                     const std::string& name = "terrain");
// The same with a given elevation map, z = z0_m + range_m * sample (samples clamped to [0, 1]):
// for a field whose samples are rewritten later (mujoco_physics.h's moving windows).
MujocoTerrain MakeHeightFieldTerrain(const terrain::Heightfield& field, double friction,
                                     const std::string& name, double z0_m, double range_m);

}  // namespace mtac::mjsim
