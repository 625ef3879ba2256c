#include "hrl/categorical_ppo_update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "core/error.h"
#include "hrl/categorical_policy.h"
#include "rl/adam.h"
#include "rl/ppo_loss.h"

namespace mtac::hrl {

CategoricalPpoUpdate::CategoricalPpoUpdate(const rl::Ppo& ppo, int num_experts)
    : num_experts_(num_experts),
      actor_ws_(ppo.model().actor().shape(),
                static_cast<int>(ppo.storage().num_transitions() / ppo.config().num_mini_batches)),
      critic_ws_(ppo.model().critic().shape(), actor_ws_.max_rows()),
      observations_(static_cast<size_t>(actor_ws_.max_rows()) *
                    ppo.model().shape().observation_size),
      d_out_(static_cast<size_t>(actor_ws_.max_rows()) * ppo.model().action_size()),
      d_value_(actor_ws_.max_rows()),
      gradient_(ppo.model().flat_size(), 0.0f) {
  ThrowUnless(num_experts >= 2 && num_experts <= 64,
              "categorical selector: between 2 and 64 experts are supported");
}

rl::MinibatchLoss CategoricalPpoUpdate::ComputeGradient(const rl::Ppo& ppo, const int64_t* rows,
                                                        int count) {
  const rl::ActorCritic& model = ppo.model();
  const rl::RolloutStorage& s = ppo.storage();
  const rl::PpoConfig& config = ppo.config();
  const int obs_size = model.shape().observation_size;
  const int act_size = model.action_size();
  const int E = num_experts_;
  const bool duration = act_size > E;
  for (int r = 0; r < count; ++r)
    std::memcpy(observations_.data() + static_cast<size_t>(r) * obs_size, s.observation(rows[r]),
                sizeof(float) * obs_size);
  const rl::ConstMatrixMap obs(observations_.data(), count, obs_size);
  model.actor().Forward(model.params(), obs, actor_ws_);
  model.critic().Forward(model.params(), obs, critic_ws_);
  std::fill(gradient_.begin(), gradient_.end(), 0.0f);
  const std::span<const float> std(model.action_std(), act_size);
  const std::span<const float> std_old(s.action_std);
  const double weight = 1.0 / count;
  double d_std = 0.0;  // d loss / d s of the duration output
  rl::MinibatchLoss loss;
  double log_p[64];
  for (int r = 0; r < count; ++r) {
    const int64_t row = rows[r];
    const std::span<const float> out(actor_ws_.output().data() + static_cast<size_t>(r) * act_size,
                                     act_size);
    const std::span<const float> action(s.action(row), act_size);
    const double log_prob = CategoricalLogProb(action, out, std, E);
    const double ratio = std::exp(log_prob - s.log_probs[row]);
    const rl::LossTerm surrogate =
        rl::ClippedSurrogate(ratio, s.advantages[row], config.clip_param);
    const double value = critic_ws_.output()(r, 0);
    const rl::LossTerm value_term = rl::ValueLoss(value, s.values[row], s.returns[row],
                                                  config.clip_param, config.use_clipped_value_loss);
    loss.surrogate += weight * surrogate.loss;
    loss.value += weight * value_term.loss;
    loss.kl += weight * CategoricalKl(std::span<const float>(s.action_mean(row), act_size), out,
                                      std_old, std, E);
    // d surrogate / d log pi, then through log softmax: d log p_k / d z_j = [j = k] - p_j.
    const double d_log_prob = weight * surrogate.derivative * ratio;
    LogSoftmax(out.first(E), std::span<double>(log_p, E));
    const int k =
        static_cast<int>(std::max_element(action.begin(), action.begin() + E) - action.begin());
    double entropy = 0.0;
    for (int j = 0; j < E; ++j) entropy -= std::exp(log_p[j]) * log_p[j];
    loss.entropy += weight * entropy;
    float* d_out = d_out_.data() + static_cast<size_t>(r) * act_size;
    for (int j = 0; j < E; ++j) {
      const double p = std::exp(log_p[j]);
      // -entropy_coef H: d H / d z_j = -p_j (log p_j + H).
      d_out[j] = static_cast<float>(d_log_prob * ((j == k ? 1.0 : 0.0) - p) +
                                    weight * config.entropy_coef * p * (log_p[j] + entropy));
    }
    if (duration) {
      const double u = action[E], mu = out[E], sd = std[E];
      d_out[E] = static_cast<float>(d_log_prob * (u - mu) / (sd * sd));
      d_std += d_log_prob * ((u - mu) * (u - mu) / (sd * sd * sd) - 1.0 / sd);
    }
    d_value_[r] = static_cast<float>(weight * config.value_loss_coef * value_term.derivative);
  }
  model.actor().Backward(model.params(), obs, rl::ConstMatrixMap(d_out_.data(), count, act_size),
                         actor_ws_, gradient_.data());
  model.critic().Backward(model.params(), obs, rl::ConstMatrixMap(d_value_.data(), count, 1),
                          critic_ws_, gradient_.data());
  if (duration) {
    // The Gaussian entropy 1/2 + ln(2 pi)/2 + ln s: d(-entropy_coef H) / d s = -entropy_coef / s.
    gradient_[model.std_offset() + E] = static_cast<float>(d_std - config.entropy_coef / std[E]);
    loss.entropy += 0.5 + 0.5 * std::log(2.0 * M_PI) + std::log(std[E]);
  }
  return loss;
}

rl::UpdateStats CategoricalPpoUpdate::Update(rl::Ppo& ppo) {
  return ppo.Update(
      [&](const int64_t* rows, int count) { return ComputeGradient(ppo, rows, count); }, gradient_);
}

}  // namespace mtac::hrl
