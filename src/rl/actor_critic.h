#pragma once
// The actor-critic of rsl_rl: a Gaussian policy whose mean is the actor MLP (obs -> action) and
// whose standard deviation is a free, state-independent vector, plus a separate critic MLP
// (obs -> value); no shared trunk, no observation normalisation.
//
// All trainable values sit in one flat, 64-byte aligned buffer, so gradient clipping and Adam are
// single passes: [actor layer 0 weight, bias, layer 1 ..., critic layer 0 ..., std], each tensor
// starting on a 64-byte line (padding entries are zero and stay zero).

#include <cstdint>
#include <string>
#include <vector>

#include "rl/matrix.h"
#include "rl/mlp.h"

namespace mtac::rl {

struct ActorCriticShape {
  int observation_size = 0;
  int action_size = 0;
  std::vector<int> actor_hidden_dims;
  std::vector<int> critic_hidden_dims;
  Activation activation = Activation::kElu;
};

// One named tensor inside the flat buffer, e.g. "actor/layer_0/weight" with dims {in, out}.
struct ParameterTensor {
  std::string name;
  size_t offset = 0;
  std::vector<uint64_t> dims;
  size_t size() const;
};

class ActorCritic {
 public:
  explicit ActorCritic(const ActorCriticShape& shape);

  const ActorCriticShape& shape() const { return shape_; }
  const Mlp& actor() const { return actor_; }
  const Mlp& critic() const { return critic_; }
  int action_size() const { return shape_.action_size; }
  size_t std_offset() const { return std_offset_; }
  // Length of the flat buffer, padding included.
  size_t flat_size() const { return flat_size_; }
  // Every tensor of the flat buffer in layout order (the checkpoint's dataset list).
  const std::vector<ParameterTensor>& tensors() const { return tensors_; }

  // Actor and critic by PyTorch's default Linear init (actor stream first), std = init_noise_std.
  void Initialize(Rng& actor_rng, Rng& critic_rng, double init_noise_std);

  float* params() { return params_.data(); }
  const float* params() const { return params_.data(); }
  const float* action_std() const { return params_.data() + std_offset_; }
  double mean_action_std() const;

 private:
  ActorCriticShape shape_;
  Mlp actor_;
  Mlp critic_;
  size_t std_offset_ = 0;
  size_t flat_size_ = 0;
  AlignedFloats params_;
  std::vector<ParameterTensor> tensors_;
};

// The first parameter of `model` that is NaN or infinite, as "NAME[k] = VALUE"; empty when all
// are finite.
std::string NonFiniteParameter(const ActorCritic& model);

}  // namespace mtac::rl
