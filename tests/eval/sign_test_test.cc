// The exact sign test against hand-computed binomial tails.

#include <catch2/catch.hpp>

#include "eval/sign_test.h"

namespace mtac::eval {

TEST_CASE("the sign test's p-value is twice the binomial tail of the smaller count") {
  // 5 vs 0 discordant pairs: 2 * (1/2)^5 = 1/16.
  CHECK(SignTestPValue(5, 0) == Approx(0.0625));
  CHECK(SignTestPValue(0, 5) == Approx(0.0625));
  // 8 vs 2: 2 * (1 + 10 + 45) / 1024 = 112 / 1024.
  CHECK(SignTestPValue(8, 2) == Approx(112.0 / 1024.0));
  // 6 vs 0 is the smallest all-one-way count below 0.05: 2 / 64.
  CHECK(SignTestPValue(6, 0) == Approx(0.03125));
  // Balanced counts and no discordant pair: no evidence either way.
  CHECK(SignTestPValue(3, 3) == 1.0);
  CHECK(SignTestPValue(0, 0) == 1.0);
  // Large n stays finite and symmetric: 70 vs 30 (z about 4) is far below 0.001.
  CHECK(SignTestPValue(70, 30) < 1e-3);
  CHECK(SignTestPValue(70, 30) == Approx(SignTestPValue(30, 70)));
  CHECK_THROWS_WITH(SignTestPValue(-1, 2), "sign test: expected non-negative counts, got -1 and 2");
}

}  // namespace mtac::eval
