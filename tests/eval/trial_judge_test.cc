// The completion rule on hand-built trajectories: crossing the line, late, fallen, off the course.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "eval/trial_judge.h"

namespace mtac::eval {
namespace {

const CourseLimits kCourse{/*start_x_m=*/0.0, /*finish_x_m=*/10.0, /*y_min_m=*/-2.0,
                           /*y_max_m=*/2.0};
constexpr double kDt = 0.02;

// Runs a straight walk at `speed` m/s (x = speed * t); `fall_at` terminates at that step.
TrialJudge Walk(double speed_mps, long limit_steps, long fall_at = -1, double y_m = 0.0) {
  TrialJudge judge(kCourse, limit_steps, kDt);
  for (long step = 1; step <= limit_steps + 10 && !judge.decided(); ++step)
    judge.Update(speed_mps * step * kDt, y_m, step == fall_at, false);
  return judge;
}

TEST_CASE("a robot that crosses the finish line in time finishes, at the crossing step") {
  // 1 m/s: x reaches 10 m at step 500 (10 s).
  const TrialJudge j = Walk(1.0, 1000);
  REQUIRE(j.outcome() == TrialOutcome::kFinished);
  REQUIRE(j.success());
  REQUIRE(j.steps() == 500);
  REQUIRE(j.duration_s() == Approx(10.0));
  REQUIRE(j.distance_m() == Approx(10.0));
}

TEST_CASE("crossing in the last allowed step still counts; one step later is too late") {
  REQUIRE(Walk(1.0, 500).outcome() == TrialOutcome::kFinished);
  const TrialJudge late = Walk(1.0, 499);
  REQUIRE(late.outcome() == TrialOutcome::kTimedOut);
  REQUIRE_FALSE(late.success());
  REQUIRE(late.steps() == 499);
  REQUIRE(late.distance_m() == Approx(9.98));
}

TEST_CASE("a termination is a fall, even in the step the line is crossed") {
  const TrialJudge fell = Walk(1.0, 1000, /*fall_at=*/200);
  REQUIRE(fell.outcome() == TrialOutcome::kFell);
  REQUIRE(fell.steps() == 200);
  // The position reported with the termination is a reset state and is not used.
  REQUIRE(fell.distance_m() == Approx(199 * kDt));
  REQUIRE(Walk(1.0, 1000, /*fall_at=*/500).outcome() == TrialOutcome::kFell);
}

TEST_CASE("leaving the course sideways ends the trial") {
  REQUIRE(Walk(1.0, 1000, -1, /*y_m=*/2.5).outcome() == TrialOutcome::kLeftCourse);
  REQUIRE(Walk(1.0, 1000, -1, /*y_m=*/-2.01).outcome() == TrialOutcome::kLeftCourse);
  REQUIRE(Walk(1.0, 1000, -1, /*y_m=*/1.99).outcome() == TrialOutcome::kFinished);
}

TEST_CASE("a simulation failure is its own outcome and a decided trial stays decided") {
  TrialJudge j(kCourse, 100, kDt);
  REQUIRE(j.Update(1.0, 0.0, false, false) == TrialOutcome::kRunning);
  REQUIRE(j.Update(1.0, 0.0, true, true) == TrialOutcome::kSimFailure);
  REQUIRE(j.Update(20.0, 0.0, false, false) == TrialOutcome::kSimFailure);
  REQUIRE(j.steps() == 2);
  REQUIRE(std::string(OutcomeName(j.outcome())) == "sim_failure");
}

TEST_CASE("a robot standing still times out at exactly the limit") {
  TrialJudge j(kCourse, 50, kDt);
  long steps = 0;
  while (!j.decided()) {
    j.Update(0.0, 0.0, false, false);
    ++steps;
  }
  REQUIRE(steps == 50);
  REQUIRE(j.outcome() == TrialOutcome::kTimedOut);
  REQUIRE(j.duration_s() == Approx(1.0));
}

}  // namespace
}  // namespace mtac::eval

namespace mtac::eval {

TEST_CASE("a robot that stops making headway for the stated time is stuck, not timed out") {
  const StuckRule rule{/*window_s=*/2.0, /*progress_m=*/0.5};
  // Walks 1 m/s for 3 s (to x = 3 m), then stands; progress last counted at x = 3.0 (step 150,
  // 3.0 m >= 2.5 + 0.5), so it is stuck 2 s (100 steps) later, at step 250.
  TrialJudge stands(kCourse, 1000, kDt, rule);
  for (long step = 1; step <= 1000 && !stands.decided(); ++step)
    stands.Update(std::min(step * kDt, 3.0), 0.0, false, false);
  REQUIRE(stands.outcome() == TrialOutcome::kStuck);
  CHECK(stands.steps() == 250);
  CHECK(stands.distance_m() == Approx(3.0));
  CHECK(std::string(OutcomeName(TrialOutcome::kStuck)) == "stuck");
  // Creeping at 0.3 m/s gains 0.5 m every 1.67 s, inside the window: never stuck, it finishes.
  TrialJudge creeps(kCourse, 5000, kDt, rule);
  for (long step = 1; step <= 5000 && !creeps.decided(); ++step)
    creeps.Update(0.3 * step * kDt, 0.0, false, false);
  CHECK(creeps.outcome() == TrialOutcome::kFinished);
  // Rocking back and forth by 1 m around x = 1 m makes no progress past its best.
  TrialJudge rocks(kCourse, 5000, kDt, rule);
  for (long step = 1; step <= 5000 && !rocks.decided(); ++step)
    rocks.Update(1.0 + 0.5 * std::sin(step * kDt), 0.0, false, false);
  CHECK(rocks.outcome() == TrialOutcome::kStuck);
  // Without the rule (window 0) the same robot times out at the limit.
  TrialJudge no_rule(kCourse, 1000, kDt);
  for (long step = 1; step <= 1000 && !no_rule.decided(); ++step)
    no_rule.Update(std::min(step * kDt, 3.0), 0.0, false, false);
  CHECK(no_rule.outcome() == TrialOutcome::kTimedOut);
}

}  // namespace mtac::eval
