#pragma once
// Algorithm 1's inner loop for one robot: a decision holds for a whole number of control steps,
// then the high-level policy decides again.
//
//   DecisionClock clock;            // due at once
//   if (clock.due()) clock.Start(decision.duration_steps);
//   ... apply the expert ...; clock.Tick();   // once per control step

namespace mtac::hrl {

class DecisionClock {
 public:
  // True when the high-level policy must decide before the next control step.
  bool due() const { return remaining_steps_ <= 0; }
  // Control steps left of the current decision (0 when due).
  int remaining_steps() const { return remaining_steps_; }
  // Control steps the current decision has run so far.
  int elapsed_steps() const { return elapsed_steps_; }
  // A new decision holding for `duration_steps` (>= 1) control steps.
  void Start(int duration_steps);
  // One control step of the current decision has been applied.
  void Tick();
  // Forces a decision at the next step (episode start).
  void Reset() {
    remaining_steps_ = 0;
    elapsed_steps_ = 0;
  }

 private:
  int remaining_steps_ = 0;
  int elapsed_steps_ = 0;
};

}  // namespace mtac::hrl
