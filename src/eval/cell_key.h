#pragma once
// When two cells (or a cell and a course, or a cell and the paper's entry) are the same: the same
// terrain type, difficulty scale and commanded speed. Scales and speeds are read back from YAML
// and HDF5, so numbers are equal within 1e-9; a NaN scale (the test map's held-out courses)
// equals only NaN. The one rule for every comparison of cells (evaluation, report, the paper's
// numbers).

#include <cmath>
#include <string>

namespace mtac::eval {

inline bool SameDifficultyScale(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= 1e-9;
}

inline bool SameSpeed(double a_mps, double b_mps) { return std::abs(a_mps - b_mps) <= 1e-9; }

inline bool SameCell(const std::string& type_a, double scale_a, double speed_a_mps,
                     const std::string& type_b, double scale_b, double speed_b_mps) {
  return type_a == type_b && SameDifficultyScale(scale_a, scale_b) &&
         SameSpeed(speed_a_mps, speed_b_mps);
}

}  // namespace mtac::eval
