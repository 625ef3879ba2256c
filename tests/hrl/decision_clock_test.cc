// Algorithm 1's hold: a decision of d control steps is applied exactly d times, then the robot
// decides again.

#include "hrl/decision_clock.h"

#include <catch2/catch.hpp>

using mtac::hrl::DecisionClock;

TEST_CASE("A decision holds for exactly its duration, then is due again", "[hrl][clock]") {
  DecisionClock clock;
  CHECK(clock.due());  // a new episode decides at once
  for (int duration : {1, 3, 7}) {
    clock.Start(duration);
    int applied = 0;
    while (!clock.due()) {
      CHECK(clock.remaining_steps() == duration - applied);
      clock.Tick();
      ++applied;
    }
    CHECK(applied == duration);
    CHECK(clock.elapsed_steps() == duration);
  }
  clock.Start(5);
  clock.Tick();
  clock.Reset();  // an episode restart cuts the decision
  CHECK(clock.due());
  CHECK_THROWS(clock.Start(0));
}
