// rsl_rl's loss terms at chosen ratios and the adaptive learning-rate rule.
#include <catch2/catch.hpp>

#include "rl/ppo_loss.h"

namespace mtac::rl {
namespace {

TEST_CASE("Clipped surrogate at chosen ratios", "[ppo_loss]") {
  const double clip = 0.2;
  // Positive advantage: the gain is capped above 1 + clip; below 1 - clip the unclipped term
  // (larger loss) is chosen and keeps its gradient.
  LossTerm t = ClippedSurrogate(1.1, 2.0, clip);
  CHECK(t.loss == Approx(-2.2));
  CHECK(t.derivative == Approx(-2.0));
  t = ClippedSurrogate(1.5, 2.0, clip);
  CHECK(t.loss == Approx(-2.4));  // -A * 1.2
  CHECK(t.derivative == 0.0);
  t = ClippedSurrogate(0.5, 2.0, clip);
  CHECK(t.loss == Approx(-1.0));  // max(-1.0, -1.6)
  CHECK(t.derivative == Approx(-2.0));
  // Negative advantage: capped below 1 - clip, unclipped above 1 + clip.
  t = ClippedSurrogate(0.5, -1.0, clip);
  CHECK(t.loss == Approx(0.8));  // max(0.5, 0.8)
  CHECK(t.derivative == 0.0);
  t = ClippedSurrogate(1.5, -1.0, clip);
  CHECK(t.loss == Approx(1.5));
  CHECK(t.derivative == Approx(1.0));
  t = ClippedSurrogate(1.0, -1.0, clip);
  CHECK(t.loss == Approx(1.0));
  CHECK(t.derivative == Approx(1.0));
}

TEST_CASE("Clipped value loss at chosen values", "[ppo_loss]") {
  const double clip = 0.2;
  // V moved by 0.5 from V_old = 0 towards R = 1: (V - R)^2 = 0.25, clipped (0.2 - 1)^2 = 0.64.
  LossTerm t = ValueLoss(0.5, 0.0, 1.0, clip, true);
  CHECK(t.loss == Approx(0.64));
  CHECK(t.derivative == 0.0);  // the clipped branch is flat in V
  // V moved away from R: the unclipped term is larger and keeps its gradient 2 (V - R).
  t = ValueLoss(-0.5, 0.0, 1.0, clip, true);
  CHECK(t.loss == Approx(2.25));
  CHECK(t.derivative == Approx(-3.0));
  // Inside the clip range both terms agree.
  t = ValueLoss(0.1, 0.0, 1.0, clip, true);
  CHECK(t.loss == Approx(0.81));
  CHECK(t.derivative == Approx(-1.8));
  // Unclipped loss.
  t = ValueLoss(0.5, 0.0, 1.0, clip, false);
  CHECK(t.loss == Approx(0.25));
  CHECK(t.derivative == Approx(-1.0));
}

TEST_CASE("Adaptive learning rate above, inside and below the KL band", "[ppo_loss]") {
  const double desired = 0.01;
  CHECK(AdaptLearningRate(1e-3, 0.03, desired) == Approx(1e-3 / 1.5));  // KL > 2 desired
  CHECK(AdaptLearningRate(1e-3, 0.015, desired) == 1e-3);               // inside the band
  CHECK(AdaptLearningRate(1e-3, 0.02, desired) == 1e-3);                // at 2 desired
  CHECK(AdaptLearningRate(1e-3, 0.001, desired) == Approx(1.5e-3));     // 0 < KL < desired / 2
  CHECK(AdaptLearningRate(1e-3, 0.0, desired) == 1e-3);                 // KL = 0: unchanged
  CHECK(AdaptLearningRate(1.2e-5, 0.5, desired) == kMinLearningRate);   // lower bound
  CHECK(AdaptLearningRate(9e-3, 1e-4, desired) == kMaxLearningRate);    // upper bound
}

}  // namespace
}  // namespace mtac::rl
