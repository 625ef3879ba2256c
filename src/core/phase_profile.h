#pragma once
// Where the time of a training iteration goes, phase by phase, for `mtac bench train`
// (reports/benchmarks.md). Timing is off unless a profile is attached: every probe takes a
// possibly null PhaseProfile* and costs one branch when it is null.
//
// Two kinds of figures:
// - wall_s: wall time of the phases that the calling thread runs one after the other; the
//   top-level phases of one iteration add up to its wall time (but for untimed gaps).
// - thread_s: time summed over the threads of a parallel section, for the phases inside one
//   (contact geometry inside physics; forward, loss and backward inside the gradient). Their
//   share of the section's wall time is thread_s[phase] / thread_s[section].

#include <array>
#include <chrono>
#include <string_view>

namespace mtac {

enum class Phase : int {
  // Collection, one control step after another (wall_s).
  kPolicyInference,  // actor and critic on the observations, action sampling
  kPhysics,          // the robot batch's physics steps (parallel over robots)
  kRewards,          // joint state, terminations, contact flags, rewards, statistics
  kResets,           // episode ends: curriculum moves, domain randomisation, new state
  kObservations,     // proprioception and height samples
  kCollectionOther,  // episode statistics, time-out bootstrapping, copies
  // Learning (wall_s).
  kReturns,    // last values, GAE, advantage normalisation
  kGradient,   // the minibatch gradients (parallel over work shards)
  kOptimizer,  // shard reduction, KL-adaptive rate, gradient clip, Adam
  // Inside parallel sections (thread_s).
  kPhysicsThreads,        // all of the physics section's thread time
  kContactGeometry,       // of which: terrain queries for the touching points
  kPhysicsSlowestWorker,  // per physics section, the largest thread time of one worker (summed)
  kGradientThreads,       // all of the gradient section's thread time
  kForward,               // of which: actor and critic forward passes
  kLoss,                  // of which: per-sample surrogate, value and KL terms
  kBackward,              // of which: back-propagation
  kCount
};
inline constexpr int kNumPhases = static_cast<int>(Phase::kCount);

std::string_view PhaseName(Phase phase);

using PhaseClock = std::chrono::steady_clock;

inline double SecondsBetween(PhaseClock::time_point a, PhaseClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct PhaseProfile {
  std::array<double, kNumPhases> wall_s{};
  std::array<double, kNumPhases> thread_s{};
  int iterations = 0;

  double& wall(Phase p) { return wall_s[static_cast<int>(p)]; }
  double& thread(Phase p) { return thread_s[static_cast<int>(p)]; }
  double wall(Phase p) const { return wall_s[static_cast<int>(p)]; }
  double thread(Phase p) const { return thread_s[static_cast<int>(p)]; }
  void Clear() { *this = PhaseProfile{}; }
};

// Assigns the time since the last lap (or construction) to a phase: lap(kRewards) after the
// reward code, lap(kObservations) after the observation code, and so on. Does nothing (and reads
// no clock) when the profile is null.
class PhaseLaps {
 public:
  explicit PhaseLaps(PhaseProfile* profile) : profile_(profile) {
    if (profile_) last_ = PhaseClock::now();
  }
  void Lap(Phase phase) {
    if (!profile_) return;
    const auto now = PhaseClock::now();
    profile_->wall(phase) += SecondsBetween(last_, now);
    last_ = now;
  }

 private:
  PhaseProfile* profile_;
  PhaseClock::time_point last_{};
};

// Accumulates the time between construction and destruction into one thread-local slot (a
// double owned by the calling thread, e.g. a worker's or a shard's), when `slot` is not null.
class ScopedThreadTime {
 public:
  explicit ScopedThreadTime(double* slot) : slot_(slot) {
    if (slot_) start_ = PhaseClock::now();
  }
  ~ScopedThreadTime() {
    if (slot_) *slot_ += SecondsBetween(start_, PhaseClock::now());
  }
  ScopedThreadTime(const ScopedThreadTime&) = delete;
  ScopedThreadTime& operator=(const ScopedThreadTime&) = delete;

 private:
  double* slot_;
  PhaseClock::time_point start_{};
};

}  // namespace mtac
