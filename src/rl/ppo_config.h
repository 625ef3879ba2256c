#pragma once
// PPO settings. Defaults are the previous work's (legged_gym LeggedRobotCfgPPO passed to rsl_rl
// v1.0.2 PPO), so an empty YAML section reproduces it. YAML keys equal the field names.

#include <string>
#include <vector>

#include "core/config.h"

namespace mtac::rl {

struct PpoConfig {
  // Rollout and update schedule.
  int num_steps_per_env = 24;   // transitions collected per environment per iteration
  int num_learning_epochs = 5;  // passes over the rollout per iteration
  int num_mini_batches = 4;     // minibatches per epoch (size = num_envs * steps / this)
  // Losses.
  double clip_param = 0.2;  // PPO ratio clip epsilon, also the value clip range
  double entropy_coef = 0.01;
  double value_loss_coef = 1.0;
  bool use_clipped_value_loss = true;
  // Optimiser: Adam (beta 0.9 / 0.999, eps 1e-8) with global gradient-norm clipping.
  double learning_rate = 1e-3;        // initial learning rate
  std::string schedule = "adaptive";  // "adaptive" (KL-driven) or "fixed"
  double desired_kl = 0.01;           // adaptive: target KL per minibatch
  double max_grad_norm = 1.0;
  // Returns.
  double gamma = 0.99;  // discount per step
  double lam = 0.95;    // GAE lambda
  // Policy and value networks.
  double init_noise_std = 1.0;  // initial action standard deviation (every dimension)
  std::vector<int> actor_hidden_dims{512, 256, 128};
  std::vector<int> critic_hidden_dims{512, 256, 128};
  std::string activation = "elu";  // of the hidden layers: elu, relu, tanh or identity
  // Fixed work partition, part of the numerics (never the thread count): each minibatch and each
  // rollout batch is split into num_work_shards contiguous parts with one gradient buffer each,
  // summed in shard order; a shard processes its rows in chunks of gradient_chunk_rows. Under
  // mpirun each rank computes a contiguous range of the shards (at least one), so the shard count
  // bounds the ranks and the numbers do not depend on them (docs/cluster.md).
  int num_work_shards = 2;
  int gradient_chunk_rows = 1024;
  // Arithmetic of the update's matrix products (docs/rl.md, "Precision"): "fp32", or
  // "bf16" (bfloat16 inputs and weights, float32 accumulation, float32 master weights, Adam
  // state, losses and collection-time inference; needs a CPU with AVX512_BF16). A section so
  // that the key is written out only when changed and older policies stay up to date.
  struct Numerics {
    std::string precision = "fp32";
    template <class V>
    void Visit(V& v) {
      v("precision", precision, config::Check::OneOf({"fp32", "bf16"}));
    }
    bool operator==(const Numerics&) const = default;
  } numerics;

  template <class V>
  void Visit(V& v) {
    using config::Check;
    v("num_steps_per_env", num_steps_per_env, Check::Range(1, 100000));
    v("num_learning_epochs", num_learning_epochs, Check::Range(1, 1000));
    v("num_mini_batches", num_mini_batches, Check::Range(1, 65536));
    v("clip_param", clip_param, Check::Positive());
    v("entropy_coef", entropy_coef, Check::NonNegative());
    v("value_loss_coef", value_loss_coef, Check::NonNegative());
    v("use_clipped_value_loss", use_clipped_value_loss);
    v("learning_rate", learning_rate, Check::Positive());
    v("schedule", schedule, Check::OneOf({"adaptive", "fixed"}));
    v("desired_kl", desired_kl, Check::Positive());
    v("max_grad_norm", max_grad_norm, Check::Positive());
    v("gamma", gamma, Check::Range(0.0, 1.0));
    v("lam", lam, Check::Range(0.0, 1.0));
    v("init_noise_std", init_noise_std, Check::Positive());
    v("actor_hidden_dims", actor_hidden_dims, Check::Range(1, 4096));
    v("critic_hidden_dims", critic_hidden_dims, Check::Range(1, 4096));
    v("activation", activation, Check::OneOf({"elu", "relu", "tanh", "identity"}));
    v("num_work_shards", num_work_shards, Check::Range(1, 64));
    v("gradient_chunk_rows", gradient_chunk_rows, Check::Range(1, 65536));
    v("numerics", numerics, Check::OmittedAtDefault());  // added 2026-12-17
  }

  // What the learner would allocate for `num_envs` robots, checked before it is built: "" when
  // within kMaxRolloutTransitions transitions per rollout and kMaxHiddenLayers hidden layers per
  // network, else the message.
  std::string CheckBudget(long num_envs, const std::string& num_envs_key) const {
    const long transitions = num_envs * static_cast<long>(num_steps_per_env);
    if (transitions > kMaxRolloutTransitions)
      return "ppo.num_steps_per_env: " + num_envs_key +
             " * ppo.num_steps_per_env = " + std::to_string(transitions) +
             " transitions per rollout, more than the " + std::to_string(kMaxRolloutTransitions) +
             " accepted";
    if (actor_hidden_dims.size() > kMaxHiddenLayers || critic_hidden_dims.size() > kMaxHiddenLayers)
      return "ppo.actor_hidden_dims, ppo.critic_hidden_dims: expected at most " +
             std::to_string(kMaxHiddenLayers) + " hidden layers";
    return "";
  }
  static constexpr long kMaxRolloutTransitions = 1L << 22;
  static constexpr size_t kMaxHiddenLayers = 16;
};

}  // namespace mtac::rl
