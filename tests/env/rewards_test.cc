// Reward terms at hand-picked states, their scales times dt, and the positive clip.

#include "env/rewards.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace mtac::env;

namespace {

struct Fixture {
  std::vector<double> torques = std::vector<double>(12, 0.0);
  std::vector<double> qd = std::vector<double>(12, 0.0);
  std::vector<double> qd_last = std::vector<double>(12, 0.0);
  std::vector<double> q_rel = std::vector<double>(12, 0.0);
  std::vector<float> action = std::vector<float>(12, 0.0f);
  std::vector<float> last_action = std::vector<float>(12, 0.0f);
  RewardInputs in;
  Fixture() {
    in.torques_Nm = torques;
    in.joint_vel_rad_per_s = qd;
    in.last_joint_vel_rad_per_s = qd_last;
    in.joint_pos_minus_default_rad = q_rel;
    in.action = action;
    in.last_action = last_action;
  }
};

}  // namespace

TEST_CASE("Each reward term at a hand-picked state", "[env][rewards]") {
  Fixture f;
  f.in.command = {1.0, 0.0, 0.5, 0.0};
  f.in.v_GB_B = {0.5, 0.5, 0.1};
  f.in.w_GB_B = {0.2, -0.1, 0.0};
  f.in.g_B = {0.1, 0.0, -0.995};
  f.torques[0] = 10.0;
  f.torques[5] = -20.0;
  f.qd[1] = 2.0;
  f.qd_last[1] = 1.0;
  f.q_rel[3] = -0.3;
  f.action[2] = 0.5f;
  f.last_action[2] = 0.25f;
  f.in.feet_air_time_term = -0.2;
  f.in.num_collisions = 2;
  f.in.base_height_above_ground_m = 0.45;
  f.in.feet_contact_force_excess_N = 30.0;
  RewardConfig config;
  std::array<double, kNumRewardTerms> t{};
  ComputeRewardTerms(config, f.in, 0.02, t);
  CHECK(t[kTrackingLinVel] == Approx(std::exp(-(0.25 + 0.25) / 0.25)));  // e^-2
  CHECK(t[kTrackingAngVel] == Approx(std::exp(-0.25 / 0.25)));           // e^-1
  CHECK(t[kLinVelZ] == Approx(0.01));
  CHECK(t[kAngVelXy] == Approx(0.05));
  CHECK(t[kOrientation] == Approx(0.01));
  CHECK(t[kTorques] == Approx(500.0));
  CHECK(t[kDofVel] == Approx(4.0));
  CHECK(t[kDofAcc] == Approx(1.0 / (0.02 * 0.02)));  // (2 - 1)^2 / dt^2 = 2500
  CHECK(t[kBaseHeight] == Approx(0.0025));           // (0.45 - 0.5)^2
  CHECK(t[kFeetAirTime] == Approx(-0.2));
  CHECK(t[kCollision] == 2.0);
  CHECK(t[kActionRate] == Approx(0.0625));
  CHECK(t[kStandStill] == 0.0);  // the command is not small
  CHECK(t[kFeetContactForces] == 30.0);
  // Small commands turn air time off and stand-still on.
  f.in.command = {0.05, 0.0, 0.0, 0.0};
  ComputeRewardTerms(config, f.in, 0.02, t);
  CHECK(t[kFeetAirTime] == 0.0);
  CHECK(t[kStandStill] == Approx(0.3));
}

TEST_CASE("Rewards are scale * dt * term, summed, clipped at zero, termination after",
          "[env][rewards]") {
  RewardConfig config;
  std::array<double, kNumRewardTerms> terms{};
  std::array<double, kNumRewardTerms> weighted{};
  terms[kTrackingLinVel] = 0.5;  // +1.0 * 0.02 * 0.5 = 0.01
  terms[kTorques] = 1000.0;      // -1e-5 * 0.02 * 1000 = -2e-4
  CHECK(CombineRewards(config, terms, 0.02, weighted) == Approx(0.01 - 2e-4));
  CHECK(weighted[kTrackingLinVel] == Approx(0.01));
  CHECK(weighted[kTorques] == Approx(-2e-4));
  terms[kCollision] = 2.0;  // -1 * 0.02 * 2 = -0.04 makes the sum negative
  CHECK(CombineRewards(config, terms, 0.02, weighted) == 0.0);
  config.only_positive_rewards = false;
  CHECK(CombineRewards(config, terms, 0.02, weighted) == Approx(0.01 - 2e-4 - 0.04));
  // The termination term is added after the clip.
  config.only_positive_rewards = true;
  config.scales.termination = -10.0;
  terms[kTermination] = 1.0;
  CHECK(CombineRewards(config, terms, 0.02, weighted) == Approx(-0.2));
}

TEST_CASE("Term names match the config keys", "[env][rewards]") {
  CHECK(RewardTermName(kTrackingLinVel) == "tracking_lin_vel");
  CHECK(RewardTermName(kFeetContactForces) == "feet_contact_forces");
  RewardScales s;
  s.feet_air_time = 2.0;
  CHECK(ScalesOf(s)[kFeetAirTime] == 2.0);
}
