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

TrialOutcome JudgeCourseStep(const CourseLimits& limits, double x_m, double y_m, bool terminated,
                             bool sim_failure) {
  if (sim_failure) return TrialOutcome::kSimFailure;
  if (terminated) return TrialOutcome::kFell;
  if (x_m >= limits.finish_x_m) return TrialOutcome::kFinished;
  if (y_m < limits.y_min_m || y_m > limits.y_max_m) return TrialOutcome::kLeftCourse;
  return TrialOutcome::kRunning;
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
  // The position after a termination is a reset state, so it is only taken from live steps.
  if (!sim_failure && !terminated) last_x_m_ = x_m;
  if (const TrialOutcome now = JudgeCourseStep(limits_, x_m, y_m, terminated, sim_failure);
      now != TrialOutcome::kRunning)
    return outcome_ = now;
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
