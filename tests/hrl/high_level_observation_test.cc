// The high-level observation variants: sizes and which values of the expert observation they
// carry; the reward terms at hand-picked inputs.

#include "hrl/high_level_observation.h"

#include <catch2/catch.hpp>

#include <numeric>
#include <vector>

#include "hrl/high_level_reward.h"

using namespace mtac::hrl;

TEST_CASE("The paper observation is the expert observation without the last actions",
          "[hrl][observation]") {
  ControllerConfig c;
  const HighLevelObservation o(c, 12, 48, 3, 0.02);
  REQUIRE(o.size() == 36);
  std::vector<float> low(48), out(36);
  std::iota(low.begin(), low.end(), 0.0f);
  o.Build(low, {}, -1, Eigen::Vector3d::Zero(), 0.0, nullptr, out);
  for (int j = 0; j < 36; ++j) CHECK(out[j] == low[j]);
}

TEST_CASE("The 15-value observation: twist, gravity, command and the previous expert",
          "[hrl][observation]") {
  ControllerConfig c;
  c.observation = "compact_15";
  const HighLevelObservation o(c, 12, 48, 3, 0.02);
  REQUIRE(o.size() == 15);
  std::vector<float> low(48), out(15);
  std::iota(low.begin(), low.end(), 1.0f);
  o.Build(low, {}, 2, Eigen::Vector3d::Zero(), 0.0, nullptr, out);
  for (int j = 0; j < 12; ++j) CHECK(out[j] == low[j]);
  CHECK(std::vector<float>(out.begin() + 12, out.end()) == std::vector<float>{0, 0, 1});
  o.Build(low, {}, -1, Eigen::Vector3d::Zero(), 0.0, nullptr, out);  // episode start: none
  CHECK(std::vector<float>(out.begin() + 12, out.end()) == std::vector<float>{0, 0, 0});
}

TEST_CASE("The history observation appends earlier joint rows, most recent first",
          "[hrl][observation]") {
  ControllerConfig c;
  c.observation = "paper_history";
  c.history.duration_s = 0.3;
  c.history.interval_s = 0.1;
  const HighLevelObservation o(c, 12, 48, 3, 0.02);
  REQUIRE(o.num_history_samples() == 3);
  REQUIRE(o.history_interval_steps() == 5);
  REQUIRE(o.size() == 36 + 3 * 24);
  std::vector<float> low(48), history(3 * 24), out(o.size());
  std::iota(low.begin(), low.end(), 0.0f);
  std::iota(history.begin(), history.end(), 100.0f);
  o.Build(low, history, -1, Eigen::Vector3d::Zero(), 0.0, nullptr, out);
  for (int j = 0; j < 36; ++j) CHECK(out[j] == low[j]);
  for (int j = 0; j < 72; ++j) CHECK(out[36 + j] == history[j]);
  CHECK_THROWS_WITH(o.Build(low, {}, -1, Eigen::Vector3d::Zero(), 0.0, nullptr, out),
                    "high-level observation: expected 72 history values, got 0");
}

TEST_CASE("Height samples measure the base height above flat ground", "[hrl][observation]") {
  ControllerConfig c;
  c.height_samples = true;
  c.height_grid_x = 2;
  c.height_grid_y = 2;
  const HighLevelObservation o(c, 12, 48, 3, 0.02);
  REQUIRE(o.size() == 40);
  std::vector<float> low(48, 0.0f), out(40);
  // Base 0.6 m above flat ground: clip(0.6 - 0.5 - 0, -1, 1) * 5 = 0.5 at every sample.
  o.Build(low, {}, -1, Eigen::Vector3d(3, 4, 0.6), 1.0, nullptr, out);
  for (int j = 36; j < 40; ++j) CHECK(out[j] == Approx(0.5));
}

TEST_CASE("The high-level reward terms", "[hrl][reward]") {
  HighLevelRewardConfig c;  // progress 1 per m, tracking 0.5 per s, sigma 0.25, fall 5, success 5
  HighLevelStepInputs in;
  in.progress_m = 0.02;
  in.lin_vel_error_sq = 0.0;
  in.dt_s = 0.02;
  CHECK(HighLevelStepReward(c, in) == Approx(0.02 + 0.5 * 0.02));
  in.lin_vel_error_sq = 0.25;
  CHECK(HighLevelStepReward(c, in) == Approx(0.02 + 0.5 * std::exp(-1.0) * 0.02));
  in.fell = true;
  CHECK(HighLevelStepReward(c, in) == Approx(0.02 + 0.5 * std::exp(-1.0) * 0.02 - 5.0));
  in.fell = false;
  in.reached_goal = true;
  CHECK(HighLevelStepReward(c, in) == Approx(0.02 + 0.5 * std::exp(-1.0) * 0.02 + 5.0));
}
