#pragma once
// Comparing difficulty scales of cells and courses: NaN (the test map's held-out courses) equals
// only NaN; numbers equal within 1e-9 (values read back from YAML and HDF5).

#include <cmath>

namespace mtac::eval {

inline bool SameDifficultyScale(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= 1e-9;
}

}  // namespace mtac::eval
