// The reward-scale curriculum: hand-computed scales along a ramp, step changes, chained ramps of
// one term, and clear errors for unknown terms or reversed ramps.

#include "env/reward_schedule.h"

#include <catch2/catch.hpp>

using mtac::env::RewardScaleRamp;
using mtac::env::RewardScales;
using mtac::env::ScheduledRewardScales;
using mtac::env::ValidateRewardSchedule;

TEST_CASE("A ramp moves one scale linearly from the config's value and then holds it",
          "[env][reward_schedule]") {
  RewardScales base;
  base.feet_air_time = 2.0;
  const std::vector<RewardScaleRamp> ramps = {{"feet_air_time", 10.0, 101, 201}};
  CHECK(ScheduledRewardScales(base, ramps, 1).feet_air_time == 2.0);
  CHECK(ScheduledRewardScales(base, ramps, 100).feet_air_time == 2.0);
  CHECK(ScheduledRewardScales(base, ramps, 101).feet_air_time == 2.0);
  CHECK(ScheduledRewardScales(base, ramps, 151).feet_air_time == Approx(6.0));  // half way
  CHECK(ScheduledRewardScales(base, ramps, 176).feet_air_time == Approx(8.0));
  CHECK(ScheduledRewardScales(base, ramps, 201).feet_air_time == 10.0);
  CHECK(ScheduledRewardScales(base, ramps, 5000).feet_air_time == 10.0);
  // Other terms are untouched.
  const RewardScales mid = ScheduledRewardScales(base, ramps, 151);
  CHECK(mid.tracking_lin_vel == base.tracking_lin_vel);
  CHECK(mid.torques == base.torques);
}

TEST_CASE("A ramp with equal start and end is a step change; later ramps start from earlier ones",
          "[env][reward_schedule]") {
  RewardScales base;
  base.torques = -1e-5;
  const std::vector<RewardScaleRamp> step = {{"torques", -4e-5, 50, 50}};
  CHECK(ScheduledRewardScales(base, step, 49).torques == -1e-5);
  CHECK(ScheduledRewardScales(base, step, 50).torques == -4e-5);
  const std::vector<RewardScaleRamp> chain = {{"feet_air_time", 3.0, 1, 11},
                                              {"feet_air_time", 0.0, 21, 31}};
  base.feet_air_time = 1.0;
  CHECK(ScheduledRewardScales(base, chain, 6).feet_air_time == Approx(2.0));
  CHECK(ScheduledRewardScales(base, chain, 15).feet_air_time == Approx(3.0));
  CHECK(ScheduledRewardScales(base, chain, 26).feet_air_time == Approx(1.5));
  CHECK(ScheduledRewardScales(base, chain, 40).feet_air_time == 0.0);
}

TEST_CASE("Unknown terms and reversed ramps are rejected, naming the entry",
          "[env][reward_schedule]") {
  CHECK(ValidateRewardSchedule({{"feet_air_time", 5.0, 10, 20}}, "reward_schedule").empty());
  const std::string unknown = ValidateRewardSchedule(
      {{"feet_air_time", 5.0, 10, 20}, {"air_time", 1.0, 1, 2}}, "reward_schedule");
  CHECK_THAT(unknown, Catch::Contains("reward_schedule[1].term: 'air_time' is not a reward term"));
  CHECK_THAT(unknown, Catch::Contains("feet_air_time"));
  RewardScaleRamp no_scale;
  no_scale.term = "torques";
  CHECK_THAT(ValidateRewardSchedule({no_scale}, "reward_schedule"),
             Catch::Contains("reward_schedule[0].scale: expected the term's scale"));
  CHECK_THROWS_WITH(ScheduledRewardScales(RewardScales{}, {{"air_time", 1.0, 1, 2}}, 1),
                    Catch::Contains("'air_time' is not a reward term"));
  CHECK_THAT(ValidateRewardSchedule({{"torques", 0.0, 20, 10}}, "reward_schedule"),
             Catch::Contains("reward_schedule[0].end_iteration: expected at least start_iteration "
                             "(20), got 10"));
}
