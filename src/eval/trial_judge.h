#pragma once
// The completion rule of an evaluation trial (docs/evaluation.md). A trial runs a robot along a
// straight course toward +x under a constant command; after every control step the judge sees the
// base position and whether the episode was ended by the environment, and decides, in this order:
//   1. ended by a simulation failure        -> sim_failure
//   2. ended by a termination (base contact) -> fell
//   3. base x at or past the finish line     -> finished (success)
//   4. base y outside the course             -> left_course
//   5. no forward progress for a while       -> stuck (base x has not gained stuck.progress_m
//      over its best so far within the last stuck.window_s; disabled when window_s is 0)
//   6. time limit reached                    -> timed_out
// so a robot that crosses the line in the step it falls has fallen, and a robot that crosses the
// line in the last allowed step has finished.

#include <string>

namespace mtac::eval {

enum class TrialOutcome { kRunning, kFinished, kFell, kTimedOut, kLeftCourse, kSimFailure, kStuck };

// "running", "finished", "fell", "timed_out", "left_course", "sim_failure", "stuck".
const char* OutcomeName(TrialOutcome outcome);

// Lines of a course in the world frame G.
struct CourseLimits {
  double start_x_m = 0.0;   // where the robot starts (distance is measured from here)
  double finish_x_m = 0.0;  // success when the base reaches it
  double y_min_m = 0.0;     // lateral extent of the course
  double y_max_m = 0.0;
};

// When a robot that makes no headway is called stuck.
struct StuckRule {
  double window_s = 0.0;    // no new best x by progress_m for this long; 0 disables the rule
  double progress_m = 0.0;  // the forward gain that counts as progress
};

// Steps 1-4 of the rule for one control step, which need no history (train-high's episodes end
// by them too, hrl/high_level_task.h): kRunning when none applies.
TrialOutcome JudgeCourseStep(const CourseLimits& limits, double x_m, double y_m, bool terminated,
                             bool sim_failure);

class TrialJudge {
 public:
  TrialJudge(const CourseLimits& limits, long time_limit_steps, double dt_s,
             const StuckRule& stuck = {});

  // After one more control step: base position and how the environment ended the episode, if it
  // did. Returns the outcome (kRunning while undecided); once decided, further calls change
  // nothing.
  TrialOutcome Update(double x_m, double y_m, bool terminated, bool sim_failure);

  TrialOutcome outcome() const { return outcome_; }
  bool decided() const { return outcome_ != TrialOutcome::kRunning; }
  bool success() const { return outcome_ == TrialOutcome::kFinished; }
  long steps() const { return steps_; }                 // control steps judged so far
  double duration_s() const { return steps_ * dt_s_; }  // simulated time until the decision
  double distance_m() const { return last_x_m_ - limits_.start_x_m; }  // forward progress

 private:
  CourseLimits limits_;
  long time_limit_steps_;
  double dt_s_;
  StuckRule stuck_;
  long steps_ = 0;
  double last_x_m_;
  double best_x_m_;     // the furthest x at which progress was last counted
  long best_step_ = 0;  // the step it was reached
  TrialOutcome outcome_ = TrialOutcome::kRunning;
};

}  // namespace mtac::eval
