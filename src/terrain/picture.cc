#include "terrain/picture.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mtac::terrain {
namespace {

using Rgb = std::array<float, 3>;

// Elevation colour ramp: deep blue (low) - green - tan - white (high).
Rgb Ramp(double t) {
  static const std::array<Rgb, 5> stops = {Rgb{0.15f, 0.25f, 0.55f}, Rgb{0.25f, 0.55f, 0.35f},
                                           Rgb{0.75f, 0.70f, 0.45f}, Rgb{0.60f, 0.45f, 0.30f},
                                           Rgb{0.97f, 0.97f, 0.97f}};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), stops.size() - 2);
  const float a = static_cast<float>(t - i);
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] * (1 - a) + stops[i + 1][k] * a;
  return c;
}

// The value at quantile q of the heights (robust colour range, ignoring deep holes).
double Quantile(std::vector<float> values, double q) {
  const size_t k = static_cast<size_t>(q * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

void SavePng(const std::filesystem::path& path, int width, int height,
             const std::vector<uint8_t>& rgb) {
  const std::filesystem::path temp = TemporaryPathFor(path);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  FILE* fp = std::fopen(temp.c_str(), "wb");
  if (!fp) throw Error(path.string() + ": cannot create picture file");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    const std::string reason = std::strerror(errno);
    std::filesystem::remove(temp);
    throw Error(path.string() + ": cannot write " + temp.string() + " (" + reason + ")");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int r = 0; r < height; ++r)
    png_write_row(png, const_cast<png_bytep>(rgb.data() + static_cast<size_t>(r) * width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) {
    const std::string reason = std::strerror(errno);
    std::filesystem::remove(temp);
    throw Error(path.string() + ": cannot write " + temp.string() + " (" + reason + ")");
  }
  CommitTemporary(temp, path);
}

}  // namespace

void WriteTerrainPicture(const TerrainMap& map, const std::filesystem::path& path) {
  const Heightfield& f = map.heightfield;
  const double lo = Quantile(f.height_m, 0.01);
  const double hi = std::max(Quantile(f.height_m, 0.995), lo + 0.05);
  const double cell = f.cell_size_m;
  // Hill-shade with light from the upper left of the image at 45 degrees elevation.
  const double light[3] = {-0.5, -0.5, std::sqrt(0.5)};
  std::vector<uint8_t> rgb(static_cast<size_t>(f.nx) * f.ny * 3);
  for (int ix = 0; ix < f.nx; ++ix) {
    for (int iy = 0; iy < f.ny; ++iy) {
      const int ax = std::max(ix - 1, 0), bx = std::min(ix + 1, f.nx - 1);
      const int ay = std::max(iy - 1, 0), by = std::min(iy + 1, f.ny - 1);
      const double dzdx = (f.at(bx, iy) - f.at(ax, iy)) / ((bx - ax) * cell);
      const double dzdy = (f.at(ix, by) - f.at(ix, ay)) / ((by - ay) * cell);
      const double norm = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
      const double shade = std::max(0.0, (-dzdx * light[0] - dzdy * light[1] + light[2]) / norm);
      const Rgb c = Ramp((f.at(ix, iy) - lo) / (hi - lo));
      const float s = static_cast<float>(0.35 + 0.65 * shade);
      for (int k = 0; k < 3; ++k)
        rgb[(static_cast<size_t>(ix) * f.ny + iy) * 3 + k] =
            static_cast<uint8_t>(std::clamp(c[k] * s * 255.0f, 0.0f, 255.0f));
    }
  }
  const auto paint = [&](double x_m, double y_m, std::array<uint8_t, 3> color) {
    const int ix = static_cast<int>(std::lround((x_m - f.origin_x_m) / cell));
    const int iy = static_cast<int>(std::lround((y_m - f.origin_y_m) / cell));
    if (ix < 0 || iy < 0 || ix >= f.nx || iy >= f.ny) return;
    for (int k = 0; k < 3; ++k) rgb[(static_cast<size_t>(ix) * f.ny + iy) * 3 + k] = color[k];
  };
  // Tile borders, then course lines on top.
  for (const Tile& t : map.tiles) {
    for (double x = t.bounds_m[0]; x <= t.bounds_m[1]; x += cell) {
      paint(x, t.bounds_m[2], {40, 40, 40});
      paint(x, t.bounds_m[3], {40, 40, 40});
    }
    for (double y = t.bounds_m[2]; y <= t.bounds_m[3]; y += cell) {
      paint(t.bounds_m[0], y, {40, 40, 40});
      paint(t.bounds_m[1], y, {40, 40, 40});
    }
  }
  for (const Course& c : map.courses) {
    for (double y = c.y_min_m; y <= c.y_max_m; y += cell) {
      paint(c.start_m[0], y, {30, 200, 60});
      paint(c.finish_x_m, y, {220, 40, 40});
    }
  }
  SavePng(path, f.ny, f.nx, rgb);
}

}  // namespace mtac::terrain
