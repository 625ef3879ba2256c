#include "core/rng.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using mtac::MakeRng;
using mtac::Rng;

TEST_CASE("A stream depends only on (seed, purpose, index)", "[core][rng]") {
  Rng a = MakeRng(1, "terrain", 3);
  Rng b = MakeRng(1, "terrain", 3);
  for (int i = 0; i < 100; ++i) REQUIRE(a.NextU64() == b.NextU64());
  std::set<uint64_t> firsts;
  firsts.insert(MakeRng(1, "terrain", 3).NextU64());
  firsts.insert(MakeRng(2, "terrain", 3).NextU64());
  firsts.insert(MakeRng(1, "terrain", 4).NextU64());
  firsts.insert(MakeRng(1, "policy", 3).NextU64());
  CHECK(firsts.size() == 4);
}

TEST_CASE("Uniform draws stay in range and cover it", "[core][rng]") {
  Rng rng(42);
  std::set<int64_t> seen;
  double sum = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const int64_t k = rng.UniformInt(-3, 3);
    REQUIRE(k >= -3);
    REQUIRE(k <= 3);
    seen.insert(k);
    const double u = rng.Uniform01();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  CHECK(seen.size() == 7);
  CHECK(sum / 20000 == Approx(0.5).margin(0.01));
}

TEST_CASE("Normal draws have zero mean and unit variance", "[core][rng]") {
  Rng rng(7);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal();
    sum += x;
    sum_sq += x * x;
  }
  CHECK(sum / n == Approx(0.0).margin(0.02));
  CHECK(sum_sq / n == Approx(1.0).margin(0.03));
}

TEST_CASE("Saving and restoring the state continues the same stream", "[core][rng]") {
  Rng rng(5);
  for (int i = 0; i < 10; ++i) rng.NextU64();
  (void)rng.Normal();  // leaves a cached normal
  const Rng::State state = rng.state();
  const bool has = rng.has_cached_normal();
  const double cached = rng.cached_normal();
  const double expected_normal = rng.Normal();
  const uint64_t expected_next = rng.NextU64();
  Rng restored(0);
  restored.set_state(state);
  restored.set_cached_normal(has, cached);
  CHECK(restored.Normal() == expected_normal);
  CHECK(restored.NextU64() == expected_next);
}
