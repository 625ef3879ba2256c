#include "eval/trial_judge.h"

namespace mtac::eval {

const char* OutcomeName(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::kRunning:
      return "running";
    case TrialOutcome::kFinished:
      return "finished";
    case TrialOutcome::kFell:
      return "fell";
    case TrialOutcome::kTimedOut:
      return "timed_out";
    case TrialOutcome::kLeftCourse:
      return "left_course";
    case TrialOutcome::kSimFailure:
      return "sim_failure";
    case TrialOutcome::kStuck:
      return "stuck";
  }
  return "unknown";
}

TrialJudge::TrialJudge(const CourseLimits& limits, long time_limit_steps, double dt_s,
                       const StuckRule& stuck)
    : limits_(limits),
      time_limit_steps_(time_limit_steps),
      dt_s_(dt_s),
      stuck_(stuck),
      last_x_m_(limits.start_x_m),
      best_x_m_(limits.start_x_m) {}

TrialOutcome TrialJudge::Update(double x_m, double y_m, bool terminated, bool sim_failure) {
  if (decided()) return outcome_;
  ++steps_;
  if (sim_failure) return outcome_ = TrialOutcome::kSimFailure;
  if (terminated) return outcome_ = TrialOutcome::kFell;
  // The position after a termination is a reset state, so it is only taken from live steps.
  last_x_m_ = x_m;
  if (x_m >= limits_.finish_x_m) return outcome_ = TrialOutcome::kFinished;
  if (y_m < limits_.y_min_m || y_m > limits_.y_max_m) return outcome_ = TrialOutcome::kLeftCourse;
  if (x_m >= best_x_m_ + stuck_.progress_m) {
    best_x_m_ = x_m;
    best_step_ = steps_;
  } else if (stuck_.window_s > 0.0 && (steps_ - best_step_) * dt_s_ >= stuck_.window_s - 1e-9) {
    return outcome_ = TrialOutcome::kStuck;
  }
  if (steps_ >= time_limit_steps_) return outcome_ = TrialOutcome::kTimedOut;
  return outcome_;
}

}  // namespace mtac::eval
