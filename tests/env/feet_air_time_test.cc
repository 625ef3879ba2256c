#include "env/feet_air_time.h"

#include <catch2/catch.hpp>

using mtac::env::FeetAirTime;

TEST_CASE("Feet air time rewards (t_air - 0.5) at the first contact, with contact filtering",
          "[env][air_time]") {
  FeetAirTime air(1);
  const bool on = true, off = false;
  // Stance: no reward, air time stays 0.
  CHECK(air.Update(&on, 0.02) == 0.0);
  // Lift-off: the first step off is still a filtered contact (OR with the last step).
  CHECK(air.Update(&off, 0.02) == 0.0);
  CHECK(air.air_time_s(0) == 0.0);
  // 30 steps in the air accumulate 0.6 s.
  for (int i = 0; i < 30; ++i) CHECK(air.Update(&off, 0.02) == 0.0);
  CHECK(air.air_time_s(0) == Approx(0.6));
  // Touch-down: reward (0.6 + 0.02) - 0.5, then the timer resets.
  CHECK(air.Update(&on, 0.02) == Approx(0.12));
  CHECK(air.last_swing_times_s()[0] == Approx(0.62));
  CHECK(air.air_time_s(0) == 0.0);
  CHECK(air.Update(&on, 0.02) == 0.0);
}

TEST_CASE("A contact flickering every step never earns air time", "[env][air_time]") {
  FeetAirTime air(1);
  for (int i = 0; i < 20; ++i) {
    const bool c = i % 2 == 0;
    CHECK(air.Update(&c, 0.02) == 0.0);
  }
}
