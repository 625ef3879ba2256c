#pragma once
// The built-in continuous-control task that proves the learner learns: a batch of 2-D point
// masses, each pushed by a bounded force towards its own goal. SI units, no Simbody.
//
// Per environment: position p and goal g, both drawn uniformly from [-1, 1]^2 m at reset,
// velocity v (starts at 0). Action a in R^2 is clipped to [-1, 1]^2; with dt = 0.1 s,
//   v <- v + dt (kAccelGain a - kDamping v),   p <- p + dt v.
// Observation (4): [g - p (m), v (m/s)]. Reward per step: 1 - tanh(|g - p|) - 0.01 |a|^2.
// An episode ends by termination when |p_x| or |p_y| exceeds kArenaHalfWidth_m, or by time-out
// after kEpisodeLength steps. Each environment owns the stream MakeRng(seed, "point_mass", i).
// The class is copyable: a copy is a complete snapshot of the batch.

#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "env/vec_env.h"

namespace mtac::rl {

class PointMassEnv : public env::VecEnv {
 public:
  static constexpr int kObservationSize = 4;
  static constexpr int kActionSize = 2;
  static constexpr int kEpisodeLength = 50;
  static constexpr double kDt_s = 0.1;
  static constexpr double kAccelGain = 4.0;  // m/s^2 per unit action
  static constexpr double kDamping = 1.0;    // 1/s
  static constexpr double kArenaHalfWidth_m = 2.5;

  PointMassEnv(int num_envs, uint64_t seed);

  int num_envs() const override { return static_cast<int>(states_.size()); }
  int observation_size() const override { return kObservationSize; }
  int action_size() const override { return kActionSize; }
  void Reset() override;
  void GetObservations(std::span<float> observations) const override;
  void Step(std::span<const float> actions, const env::StepOutput& output) override;

 private:
  struct State {
    double p[2] = {0, 0};
    double v[2] = {0, 0};
    double goal[2] = {0, 0};
    int steps = 0;
  };
  void ResetOne(int i);

  std::vector<State> states_;
  std::vector<Rng> rngs_;
};

}  // namespace mtac::rl
