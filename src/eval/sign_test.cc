#include "eval/sign_test.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mtac::eval {

double SignTestPValue(int64_t a_only, int64_t b_only) {
  if (a_only < 0 || b_only < 0)
    throw Error("sign test: expected non-negative counts, got " + std::to_string(a_only) + " and " +
                std::to_string(b_only));
  const int64_t n = a_only + b_only;
  if (n == 0) return 1.0;
  const int64_t k = std::min(a_only, b_only);
  // P[X <= k] = sum_{i <= k} C(n, i) / 2^n, with the terms in logs (n may be in the hundreds).
  double tail = 0.0;
  for (int64_t i = 0; i <= k; ++i)
    tail +=
        std::exp(std::lgamma(static_cast<double>(n + 1)) - std::lgamma(static_cast<double>(i + 1)) -
                 std::lgamma(static_cast<double>(n - i + 1)) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

}  // namespace mtac::eval
