// PpoConfig: the previous work's defaults, strict YAML loading and a lossless YAML round trip.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "rl/ppo_config.h"

namespace mtac::rl {
namespace {

TEST_CASE("PpoConfig defaults are legged_gym's PPO settings", "[ppo_config]") {
  const PpoConfig c = config::LoadFromText<PpoConfig>("{}", "test.yaml");
  CHECK(c.num_steps_per_env == 24);
  CHECK(c.num_learning_epochs == 5);
  CHECK(c.num_mini_batches == 4);
  CHECK(c.clip_param == 0.2);
  CHECK(c.entropy_coef == 0.01);
  CHECK(c.value_loss_coef == 1.0);
  CHECK(c.use_clipped_value_loss);
  CHECK(c.learning_rate == 1e-3);
  CHECK(c.schedule == "adaptive");
  CHECK(c.desired_kl == 0.01);
  CHECK(c.gamma == 0.99);
  CHECK(c.lam == 0.95);
  CHECK(c.max_grad_norm == 1.0);
  CHECK(c.init_noise_std == 1.0);
  CHECK(c.actor_hidden_dims == std::vector<int>{512, 256, 128});
  CHECK(c.critic_hidden_dims == std::vector<int>{512, 256, 128});
  CHECK(c.activation == "elu");
}

TEST_CASE("PpoConfig loads strictly from YAML and round-trips", "[ppo_config]") {
  const PpoConfig c = config::LoadFromText<PpoConfig>(
      "actor_hidden_dims: [128, 64, 32]\nlearning_rate: 5.0e-4\nschedule: fixed\n", "flat.yaml");
  CHECK(c.actor_hidden_dims == std::vector<int>{128, 64, 32});
  CHECK(c.learning_rate == 5e-4);
  CHECK(c.schedule == "fixed");
  const PpoConfig again = config::LoadFromText<PpoConfig>(config::ToYaml(c), "round trip");
  CHECK(config::ToYaml(again) == config::ToYaml(c));

  REQUIRE_THROWS_WITH(
      config::LoadFromText<PpoConfig>("learning_rate: -1\n", "bad.yaml"),
      "bad.yaml: learning_rate: expected a positive number (at most 1e9 in magnitude), got -1");
  REQUIRE_THROWS_WITH(config::LoadFromText<PpoConfig>("schedule: cosine\n", "bad.yaml"),
                      Catch::Matchers::Contains("bad.yaml: schedule:"));
  REQUIRE_THROWS_WITH(config::LoadFromText<PpoConfig>("num_epochs: 3\n", "bad.yaml"),
                      Catch::Matchers::Contains("num_epochs"));
}

}  // namespace
}  // namespace mtac::rl
