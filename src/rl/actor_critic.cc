#include "rl/actor_critic.h"

#include <algorithm>
#include <cmath>

namespace mtac::rl {

namespace {

void AddMlpTensors(const Mlp& mlp, const std::string& prefix, std::vector<ParameterTensor>& out) {
  for (int l = 0; l < mlp.shape().num_layers(); ++l) {
    const uint64_t in = mlp.shape().layer_input_size(l);
    const uint64_t o = mlp.shape().layer_output_size(l);
    const std::string layer = prefix + "/layer_" + std::to_string(l);
    out.push_back({layer + "/weight", mlp.weight_offset(l), {in, o}});
    out.push_back({layer + "/bias", mlp.bias_offset(l), {o}});
  }
}

}  // namespace

size_t ParameterTensor::size() const {
  size_t n = 1;
  for (uint64_t d : dims) n *= d;
  return n;
}

ActorCritic::ActorCritic(const ActorCriticShape& shape)
    : shape_(shape),
      actor_({shape.observation_size, shape.actor_hidden_dims, shape.action_size, shape.activation},
             0),
      critic_({shape.observation_size, shape.critic_hidden_dims, 1, shape.activation},
              actor_.end_offset()),
      std_offset_(critic_.end_offset()),
      flat_size_(std_offset_ + RoundUpToLine(shape.action_size)),
      params_(flat_size_, 0.0f) {
  AddMlpTensors(actor_, "actor", tensors_);
  AddMlpTensors(critic_, "critic", tensors_);
  tensors_.push_back({"policy/std", std_offset_, {static_cast<uint64_t>(shape.action_size)}});
}

void ActorCritic::Initialize(Rng& actor_rng, Rng& critic_rng, double init_noise_std) {
  std::fill(params_.begin(), params_.end(), 0.0f);
  actor_.InitializePyTorchDefault(params_.data(), actor_rng);
  critic_.InitializePyTorchDefault(params_.data(), critic_rng);
  std::fill_n(params_.data() + std_offset_, shape_.action_size, static_cast<float>(init_noise_std));
}

double ActorCritic::mean_action_std() const {
  double sum = 0.0;
  for (int j = 0; j < shape_.action_size; ++j) sum += action_std()[j];
  return sum / shape_.action_size;
}

std::string NonFiniteParameter(const ActorCritic& model) {
  for (const ParameterTensor& tensor : model.tensors()) {
    size_t count = 1;
    for (uint64_t d : tensor.dims) count *= d;
    for (size_t k = 0; k < count; ++k) {
      const float value = model.params()[tensor.offset + k];
      if (!std::isfinite(value))
        return tensor.name + "[" + std::to_string(k) + "] = " + std::to_string(value);
    }
  }
  return "";
}

}  // namespace mtac::rl
