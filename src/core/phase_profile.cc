#include "core/phase_profile.h"

namespace mtac {

std::string_view PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kPolicyInference:
      return "policy inference";
    case Phase::kPhysics:
      return "physics";
    case Phase::kRewards:
      return "rewards and terminations";
    case Phase::kResets:
      return "curriculum and resets";
    case Phase::kObservations:
      return "observations";
    case Phase::kCollectionOther:
      return "collection, other";
    case Phase::kReturns:
      return "returns (GAE)";
    case Phase::kGradient:
      return "minibatch gradients";
    case Phase::kOptimizer:
      return "clip and Adam";
    case Phase::kPhysicsThreads:
      return "physics, thread time";
    case Phase::kContactGeometry:
      return "contact geometry";
    case Phase::kPhysicsSlowestWorker:
      return "physics, slowest worker";
    case Phase::kGradientThreads:
      return "gradients, thread time";
    case Phase::kForward:
      return "forward";
    case Phase::kLoss:
      return "loss terms";
    case Phase::kBackward:
      return "backward";
    case Phase::kCount:
      break;
  }
  return "?";
}

}  // namespace mtac
