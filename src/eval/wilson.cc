#include "eval/wilson.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace mtac::eval {

Interval WilsonInterval(int64_t successes, int64_t trials, double z) {
  if (successes < 0 || trials < 0 || successes > trials || !(z > 0.0))
    throw Error("Wilson interval: expected 0 <= successes <= trials and z > 0, got " +
                std::to_string(successes) + " of " + std::to_string(trials) +
                ", z = " + std::to_string(z));
  if (trials == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  Interval interval{std::clamp(centre - half, 0.0, 1.0), std::clamp(centre + half, 0.0, 1.0)};
  // Exact ends where the algebra gives them (0/n has lower bound 0, n/n upper bound 1).
  if (successes == 0) interval.lower = 0.0;
  if (successes == trials) interval.upper = 1.0;
  return interval;
}

}  // namespace mtac::eval
