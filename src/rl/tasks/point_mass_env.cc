#include "rl/tasks/point_mass_env.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace mtac::rl {

PointMassEnv::PointMassEnv(int num_envs, uint64_t seed) : states_(num_envs) {
  ThrowUnless(num_envs > 0, "point mass: num_envs must be positive");
  for (int i = 0; i < num_envs; ++i) rngs_.push_back(MakeRng(seed, "point_mass", i));
  Reset();
}

void PointMassEnv::ResetOne(int i) {
  State& s = states_[i];
  Rng& rng = rngs_[i];
  for (int d = 0; d < 2; ++d) {
    s.p[d] = rng.Uniform(-1.0, 1.0);
    s.goal[d] = rng.Uniform(-1.0, 1.0);
    s.v[d] = 0.0;
  }
  s.steps = 0;
}

void PointMassEnv::Reset() {
  for (int i = 0; i < num_envs(); ++i) ResetOne(i);
}

void PointMassEnv::GetObservations(std::span<float> observations) const {
  // Checked without building a message string unless it fails (hot path).
  if (!(observations.size() == states_.size() * kObservationSize))
    throw Error("point mass: observation buffer has the wrong size");
  for (size_t i = 0; i < states_.size(); ++i) {
    const State& s = states_[i];
    float* o = observations.data() + i * kObservationSize;
    o[0] = static_cast<float>(s.goal[0] - s.p[0]);
    o[1] = static_cast<float>(s.goal[1] - s.p[1]);
    o[2] = static_cast<float>(s.v[0]);
    o[3] = static_cast<float>(s.v[1]);
  }
}

void PointMassEnv::Step(std::span<const float> actions, const env::StepOutput& output) {
  const size_t n = states_.size();
  // Checked without building a message string unless it fails (hot path).
  if (!(actions.size() == n * kActionSize && output.rewards.size() == n &&
        output.dones.size() == n && output.time_outs.size() == n))
    throw Error("point mass: step buffers have the wrong size");
  for (size_t i = 0; i < n; ++i) {
    State& s = states_[i];
    double action_sq = 0.0;
    for (int d = 0; d < 2; ++d) {
      const double a = std::clamp(static_cast<double>(actions[i * kActionSize + d]), -1.0, 1.0);
      action_sq += a * a;
      s.v[d] += kDt_s * (kAccelGain * a - kDamping * s.v[d]);
      s.p[d] += kDt_s * s.v[d];
    }
    const double distance = std::hypot(s.goal[0] - s.p[0], s.goal[1] - s.p[1]);
    output.rewards[i] = static_cast<float>(1.0 - std::tanh(distance) - 0.01 * action_sq);
    ++s.steps;
    const bool out_of_arena =
        std::abs(s.p[0]) > kArenaHalfWidth_m || std::abs(s.p[1]) > kArenaHalfWidth_m;
    const bool time_out = !out_of_arena && s.steps >= kEpisodeLength;
    output.dones[i] = (out_of_arena || time_out) ? 1 : 0;
    output.time_outs[i] = time_out ? 1 : 0;
    if (output.dones[i]) ResetOne(static_cast<int>(i));
  }
  GetObservations(output.observations);
}

}  // namespace mtac::rl
