#pragma once
// The Wilson score interval of a binomial proportion (Wilson 1927; Newcombe 1998, method 3):
// for k successes in n trials, p = k / n,
//   centre    = (p + z^2 / 2n) / (1 + z^2 / n)
//   half-width = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / 4n^2)
// Unlike the normal approximation it stays inside [0, 1] and is not empty at 0/n or n/n, which is
// what completion rates over 10-15 trials need.

#include <cstdint>

namespace mtac::eval {

// The two-sided 95 % standard normal quantile.
inline constexpr double kZ95 = 1.959964;

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

// The interval of `successes` out of `trials` (0 <= successes <= trials), clamped to [0, 1]; for
// trials == 0 both bounds are NaN. Throws mtac::Error for counts out of range or z <= 0.
Interval WilsonInterval(int64_t successes, int64_t trials, double z = kZ95);

}  // namespace mtac::eval
