#include "hrl/decision_clock.h"

#include "core/error.h"

namespace mtac::hrl {

void DecisionClock::Start(int duration_steps) {
  ThrowUnless(duration_steps >= 1, "DecisionClock: a decision lasts at least one control step");
  remaining_steps_ = duration_steps;
  elapsed_steps_ = 0;
}

void DecisionClock::Tick() {
  if (remaining_steps_ > 0) --remaining_steps_;
  ++elapsed_steps_;
}

}  // namespace mtac::hrl
