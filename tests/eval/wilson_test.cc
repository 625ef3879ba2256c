// Wilson score intervals against hand-computed values and Newcombe (1998), Table I, method 3.

#include "eval/wilson.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.h"

using mtac::eval::WilsonInterval;

namespace {

void CheckInterval(int64_t k, int64_t n, double lower, double upper) {
  INFO(k << "/" << n);
  const auto interval = WilsonInterval(k, n);
  CHECK(interval.lower == Approx(lower).margin(5e-5));
  CHECK(interval.upper == Approx(upper).margin(5e-5));
}

}  // namespace

TEST_CASE("Wilson intervals match known values", "[eval][wilson]") {
  // 0/n: [0, z^2 / (n + z^2)]; n/n its mirror image.
  CheckInterval(0, 10, 0.0, 0.2775);
  CheckInterval(10, 10, 0.7225, 1.0);
  CheckInterval(5, 10, 0.2366, 0.7634);
  CheckInterval(8, 15, 0.3012, 0.7519);
  // Newcombe, Statistics in Medicine 17 (1998) 857-872, Table I, method 3 (score).
  CheckInterval(81, 263, 0.2553, 0.3662);
  CheckInterval(15, 148, 0.0624, 0.1605);
  CheckInterval(0, 20, 0.0, 0.1611);
  CheckInterval(1, 29, 0.0061, 0.1718);
}

TEST_CASE("Wilson intervals have exact ends at 0/n and n/n and contain the estimate",
          "[eval][wilson]") {
  CHECK(WilsonInterval(0, 7).lower == 0.0);
  CHECK(WilsonInterval(7, 7).upper == 1.0);
  for (int n = 1; n <= 30; ++n)
    for (int k = 0; k <= n; ++k) {
      const auto interval = WilsonInterval(k, n);
      const double p = static_cast<double>(k) / n;
      CHECK(interval.lower <= p);
      CHECK(interval.upper >= p);
      CHECK(interval.lower >= 0.0);
      CHECK(interval.upper <= 1.0);
      // Symmetric under swapping successes and failures.
      const auto mirror = WilsonInterval(n - k, n);
      CHECK(interval.lower == Approx(1.0 - mirror.upper).margin(1e-12));
    }
  // Narrower with more trials at the same rate.
  CHECK(WilsonInterval(50, 100).upper - WilsonInterval(50, 100).lower <
        WilsonInterval(5, 10).upper - WilsonInterval(5, 10).lower);
}

TEST_CASE("Wilson intervals reject impossible counts and give NaN for no trials",
          "[eval][wilson]") {
  CHECK(std::isnan(WilsonInterval(0, 0).lower));
  CHECK(std::isnan(WilsonInterval(0, 0).upper));
  CHECK_THROWS_AS(WilsonInterval(11, 10), mtac::Error);
  CHECK_THROWS_AS(WilsonInterval(-1, 10), mtac::Error);
  CHECK_THROWS_AS(WilsonInterval(1, 10, 0.0), mtac::Error);
}
