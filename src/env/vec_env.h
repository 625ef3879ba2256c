#pragma once
// The vectorised-environment interface the learner trains against (as rsl_rl's VecEnv): a batch
// of num_envs independent environments stepped together. Arrays are row-major float32 with one
// row per environment. Environments that end an episode during Step() are reset inside Step(),
// so the observations it returns are those the next action is taken from.

#include <cstdint>
#include <span>

namespace mtac::env {

// Outputs of one batched step; every span is owned by the caller and has the stated size.
struct StepOutput {
  std::span<float> observations;  // (num_envs x observation_size) after any automatic reset
  std::span<float> rewards;       // (num_envs) reward of the step just taken
  std::span<uint8_t> dones;       // (num_envs) 1 when the episode ended (termination or time-out)
  std::span<uint8_t> time_outs;   // (num_envs) 1 when it ended because of the time limit only;
                                  // time_outs[i] = 1 implies dones[i] = 1
};

class VecEnv {
 public:
  virtual ~VecEnv() = default;

  virtual int num_envs() const = 0;
  // Data-parallel training (docs/cluster.md): these num_envs() environments are the block
  // [first_env(), first_env() + num_envs()) of a batch of total_envs(), the rest stepped by other
  // processes. One process holds the whole batch.
  virtual int first_env() const { return 0; }
  virtual int total_envs() const { return num_envs(); }
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;

  // Starts a new episode in every environment.
  virtual void Reset() = 0;
  // Writes the observations the next action is taken from, (num_envs x observation_size): those
  // computed by the last Reset() or returned by the last Step(). The learner calls it at the start
  // of every rollout, so its own state never goes stale.
  virtual void GetObservations(std::span<float> observations) const = 0;
  // Applies `actions` (num_envs x action_size) to every environment and advances one step.
  virtual void Step(std::span<const float> actions, const StepOutput& output) = 0;
};

}  // namespace mtac::env
