#include "mjsim/mjcf_terrain.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"

namespace mtac::mjsim {

MujocoTerrain MakeHeightFieldTerrain(const terrain::Heightfield& f, double friction,
                                     const std::string& name) {
  ThrowUnless(f.nx >= 2 && f.ny >= 2, "MuJoCo terrain: expected at least 2 x 2 samples");
  const auto [lo, hi] = std::minmax_element(f.height_m.begin(), f.height_m.end());
  return MakeHeightFieldTerrain(f, friction, name, *lo,
                                std::max(1e-3, static_cast<double>(*hi - *lo)));
}

MujocoTerrain MakeHeightFieldTerrain(const terrain::Heightfield& f, double friction,
                                     const std::string& name, double z0, double range) {
  ThrowUnless(f.nx >= 2 && f.ny >= 2, "MuJoCo terrain: expected at least 2 x 2 samples");
  ThrowUnless(range > 0.0, "MuJoCo terrain: expected a positive elevation range");
  MujocoTerrain t;
  t.data.name = name;
  t.data.nrow = f.ny;
  t.data.ncol = f.nx;
  t.data.normalized.resize(static_cast<size_t>(f.nx) * f.ny);
  for (int iy = 0; iy < f.ny; ++iy)
    for (int ix = 0; ix < f.nx; ++ix)
      t.data.normalized[static_cast<size_t>(iy) * f.nx + ix] =
          static_cast<float>(std::clamp((f.at(ix, iy) - z0) / range, 0.0, 1.0));
  const double rx = 0.5 * (f.nx - 1) * f.cell_size_m, ry = 0.5 * (f.ny - 1) * f.cell_size_m;
  char text[512];
  std::snprintf(text, sizeof text,
                "    <hfield name=\"%s\" nrow=\"%d\" ncol=\"%d\" size=\"%.17g %.17g %.17g 1\"/>\n",
                name.c_str(), f.ny, f.nx, rx, ry, range);
  t.asset_xml = text;
  std::snprintf(text, sizeof text,
                "    <geom name=\"%s\" type=\"hfield\" hfield=\"%s\" pos=\"%.17g %.17g %.17g\" "
                "contype=\"0\" conaffinity=\"1\" friction=\"%.17g 0.005 0.0001\"/>\n",
                name.c_str(), name.c_str(), f.origin_x_m + rx, f.origin_y_m + ry, z0, friction);
  t.worldbody_xml = text;
  return t;
}

}  // namespace mtac::mjsim
