#pragma once
// The exact two-sided sign test (McNemar's exact test) for paired binary outcomes: two policies
// run the same trials; of the discordant pairs, a_only are trials only policy A finished and
// b_only those only B finished. Under the null hypothesis (both equally likely to finish) a_only
// is Binomial(a_only + b_only, 1/2), and the p-value is
//   p = min(1, 2 * P[X <= min(a_only, b_only)]),  X ~ Binomial(a_only + b_only, 1/2);
// 1 when there is no discordant pair. Trials both finished or both failed carry no information
// about which policy is better.

#include <cstdint>

namespace mtac::eval {

// Throws mtac::Error for negative counts.
double SignTestPValue(int64_t a_only, int64_t b_only);

}  // namespace mtac::eval
