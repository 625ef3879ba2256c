// Reading an evaluation back for the report: trials grouped into cells with their Wilson
// intervals and means, and the representative trial of a policy and terrain type.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "report/report_data.h"

using namespace mtac::report;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("report cells and the representative rollout are chosen deterministically", "[report]") {
  Evaluation e;
  e.policies = {{"expert", "MTAC", ""}};
  EvalTrials& t = e.trials;
  // row: scale, velocity, trial, success
  const struct {
    double scale, velocity;
    int trial;
    bool success;
  } rows[] = {{0.5, 0.75, 0, true},
              {1.0, 1.75, 0, true},
              {1.0, 0.75, 1, false},
              {1.0, 0.75, 0, true},
              {0.5, 0.75, 1, false}};
  for (const auto& r : rows) {
    t.policy.push_back(0);
    t.terrain_type.push_back("steps");
    t.difficulty_scale.push_back(r.scale);
    t.velocity_mps.push_back(r.velocity);
    t.trial.push_back(r.trial);
    t.success.push_back(r.success);
    t.outcome.push_back(r.success ? "finished" : "fell");
    t.time_to_finish_s.push_back(r.success ? 9.0 : kNaN);
    t.distance_m.push_back(5.0);
    t.mean_abs_vx_error_mps.push_back(0.1);
    t.mean_abs_yaw_rate_error_rad_per_s.push_back(0.1);
    t.rollout_length.push_back(4);
  }
  // Scale 1.0, the lowest velocity, the lowest trial index: row 3.
  CHECK(RepresentativeTrial(e, 0, "steps") == 3);
  CHECK(RepresentativeTrial(e, 0, "stairs") == -1);
  t.difficulty_scale = {0.5, 0.75, 0.75, 0.75, 0.5};  // no 1.0: the largest scale
  CHECK(RepresentativeTrial(e, 0, "steps") == 3);
  t.rollout_length[3] = 0;  // no samples: not shown
  CHECK(RepresentativeTrial(e, 0, "steps") == 2);

  const auto cells = GroupCells(e);
  REQUIRE(cells.size() == 3);
  CHECK(cells[0].rows == std::vector<size_t>{0, 4});
  CHECK(cells[0].successes == 1);
  CHECK(cells[0].falls == 1);
  CHECK(cells[0].interval.lower == Approx(0.0945).margin(1e-4));
  CHECK(cells[1].rows == std::vector<size_t>{1});
  CHECK(cells[2].rows == std::vector<size_t>{2, 3});
  CHECK(cells[2].mean_time_to_finish_s == 9.0);
  CHECK(cells[2].mean_abs_vx_error_mps == Approx(0.1));
  // A trial without a live step has NaN errors: the cell's means skip it, or are NaN.
  t.mean_abs_vx_error_mps[2] = t.mean_abs_yaw_rate_error_rad_per_s[2] = kNaN;
  t.mean_abs_vx_error_mps[3] = 0.3;
  t.mean_abs_vx_error_mps[1] = t.mean_abs_yaw_rate_error_rad_per_s[1] = kNaN;
  const auto skipped = GroupCells(e);
  CHECK(skipped[2].mean_abs_vx_error_mps == Approx(0.3));
  CHECK(skipped[2].mean_abs_yaw_rate_error_rad_per_s == Approx(0.1));
  CHECK(std::isnan(skipped[1].mean_abs_vx_error_mps));
}
