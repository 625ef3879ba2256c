// Checkpoints: a bit-exact round trip, resume equals uninterrupted training, and one-line errors
// for a checkpoint of other networks, a truncated file and a foreign artifact.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "rl/checkpoint.h"
#include "rl/tasks/point_mass_env.h"

namespace mtac::rl {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

PpoConfig SmallConfig() {
  PpoConfig config;
  config.num_steps_per_env = 8;
  config.actor_hidden_dims = {16, 16};
  config.critic_hidden_dims = {16, 16};
  config.gradient_chunk_rows = 64;
  return config;
}

ArtifactHeader TestHeader(const PpoConfig& config) {
  ArtifactHeader header;
  header.stage = "rl_test";
  header.config_yaml = config::ToYaml(config);
  header.seed = 3;
  return header;
}

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("mtac_rl_checkpoint_test_" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

bool SameBits(const float* a, const float* b, size_t n) {
  return std::memcmp(a, b, n * sizeof(float)) == 0;
}

// Everything that determines future training, compared bit for bit.
void RequireSameLearningState(const OnPolicyRunner& a, const OnPolicyRunner& b) {
  const Ppo& pa = a.ppo();
  const Ppo& pb = b.ppo();
  const size_t n = pa.model().flat_size();
  REQUIRE(pb.model().flat_size() == n);
  CHECK(SameBits(pa.model().params(), pb.model().params(), n));
  CHECK(SameBits(pa.optimizer().exp_avg(), pb.optimizer().exp_avg(), n));
  CHECK(SameBits(pa.optimizer().exp_avg_sq(), pb.optimizer().exp_avg_sq(), n));
  CHECK(pa.optimizer().step() == pb.optimizer().step());
  CHECK(pa.learning_rate() == pb.learning_rate());
  CHECK(pa.permutation_rng().state() == pb.permutation_rng().state());
  for (int s = 0; s < pa.num_shards(); ++s) {
    CHECK(pa.action_noise_rng(s).state() == pb.action_noise_rng(s).state());
    CHECK(pa.action_noise_rng(s).has_cached_normal() == pb.action_noise_rng(s).has_cached_normal());
    CHECK(pa.action_noise_rng(s).cached_normal() == pb.action_noise_rng(s).cached_normal());
  }
  CHECK(a.iteration() == b.iteration());
}

TEST_CASE("Checkpoint round trip is bit-exact and resuming equals uninterrupted training",
          "[checkpoint]") {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  const PpoConfig config = SmallConfig();
  PointMassEnv env_a(32, 3);
  OnPolicyRunner a(config, env_a, 3, 1);
  for (int i = 0; i < 3; ++i) a.RunIteration();
  SaveCheckpoint(a, path, TestHeader(config));
  REQUIRE(fs::exists(path));
  REQUIRE(!fs::exists(dir.path / "checkpoint.h5.tmp"));
  const PointMassEnv env_snapshot = env_a;

  // A fresh learner (other seed, so nothing matches by construction) restored from the file.
  PointMassEnv env_b(32, 99);
  OnPolicyRunner b(config, env_b, 99, 2);
  LoadCheckpoint(path, b);
  RequireSameLearningState(a, b);

  // Continue both; the environment state is restored from the snapshot.
  env_b = env_snapshot;
  IterationStats stats_a, stats_b;
  for (int i = 0; i < 3; ++i) {
    stats_a = a.RunIteration();
    stats_b = b.RunIteration();
  }
  RequireSameLearningState(a, b);
  CHECK(stats_a.iteration == 6);
  CHECK(stats_a.update.mean_value_loss == stats_b.update.mean_value_loss);
  CHECK(stats_a.update.mean_surrogate_loss == stats_b.update.mean_surrogate_loss);

  // Inference-only loading.
  ActorCritic model(a.ppo().model().shape());
  LoadPolicyParameters(path, model);
  PointMassEnv env_c(32, 3);
  OnPolicyRunner c(config, env_c, 3, 1);
  for (int i = 0; i < 3; ++i) c.RunIteration();
  CHECK(SameBits(model.params(), c.ppo().model().params(), model.flat_size()));
}

TEST_CASE("Loading a mismatched, truncated or foreign checkpoint fails clearly", "[checkpoint]") {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  const PpoConfig config = SmallConfig();
  PointMassEnv env(32, 3);
  OnPolicyRunner runner(config, env, 3, 1);
  runner.RunIteration();
  SaveCheckpoint(runner, path, TestHeader(config));

  SECTION("other network sizes") {
    PpoConfig other = config;
    other.actor_hidden_dims = {16, 8};
    OnPolicyRunner mismatched(other, env, 3, 1);
    const std::vector<float> before(mismatched.ppo().model().params(),
                                    mismatched.ppo().model().params() + 16);
    REQUIRE_THROWS_MATCHES(
        LoadCheckpoint(path, mismatched), Error,
        Catch::Matchers::Message(path.string() +
                                 ": /actor/layer_sizes: checkpoint network is [4, 16, 16, 2], the "
                                 "configured network is [4, 16, 8, 2]"));
    CHECK(SameBits(before.data(), mismatched.ppo().model().params(), 16));  // left untouched
  }
  SECTION("other activation") {
    PpoConfig other = config;
    other.activation = "tanh";
    OnPolicyRunner mismatched(other, env, 3, 1);
    REQUIRE_THROWS_WITH(LoadCheckpoint(path, mismatched),
                        Contains("/actor/activation") && Contains("'elu'") && Contains("'tanh'"));
  }
  SECTION("other number of work shards") {
    PpoConfig other = config;
    other.num_work_shards = 3;
    OnPolicyRunner mismatched(other, env, 3, 1);
    REQUIRE_THROWS_WITH(LoadCheckpoint(path, mismatched),
                        Contains("num_action_noise_streams") && Contains("num_work_shards is 3"));
  }
  SECTION("truncated file") {
    const fs::path truncated = dir.path / "truncated.h5";
    fs::copy_file(path, truncated);
    fs::resize_file(truncated, fs::file_size(path) / 2);
    try {
      LoadCheckpoint(truncated, runner);
      FAIL("no error");
    } catch (const Error& e) {
      const std::string message = e.what();
      CHECK_THAT(message, Contains(truncated.string()));
      CHECK(message.find('\n') == std::string::npos);
    }
  }
  SECTION("not a checkpoint") {
    const fs::path foreign = dir.path / "foreign.h5";
    h5::Writer writer(foreign);
    ArtifactHeader header = TestHeader(config);
    header.schema = "mtac.terrain";
    WriteProvenance(writer, header);
    writer.Commit();
    REQUIRE_THROWS_WITH(LoadCheckpoint(foreign, runner),
                        Contains(foreign.string()) && Contains("mtac.checkpoint"));
  }
}

TEST_CASE("The episode statistics of the log continue across a checkpoint", "[checkpoint]") {
  TempDir dir;
  const fs::path path = dir.path / "episodes.h5";
  // 3 environments; episodes of 2, 3 and 5 steps of reward 1 and 0.5, past the window's 100.
  EpisodeStats a(3);
  const auto step = [](EpisodeStats& s, int t) {
    const float rewards[3] = {1.0f, 0.5f, 1.0f};
    const uint8_t dones[3] = {uint8_t(t % 2 == 1), uint8_t(t % 3 == 2), uint8_t(t % 5 == 4)};
    s.Record(rewards, dones);
  };
  for (int t = 0; t < 211; ++t) step(a, t);
  REQUIRE(a.window_size() == EpisodeStats::kWindow);
  {
    h5::Writer w(path);
    a.Save(w, "/progress/episodes");
    w.Commit();
  }
  EpisodeStats b(3);
  b.Load(h5::Reader(path), "/progress/episodes");
  CHECK(b.mean_return() == a.mean_return());
  CHECK(b.mean_length() == a.mean_length());
  CHECK(b.num_completed() == a.num_completed());
  for (int t = 211; t < 240; ++t) {  // the running episodes and the window's order carry on
    step(a, t);
    step(b, t);
    REQUIRE(b.mean_return() == a.mean_return());
    REQUIRE(b.mean_length() == a.mean_length());
  }
  EpisodeStats wrong(4);
  CHECK_THROWS_WITH(wrong.Load(h5::Reader(path), "/progress/episodes"),
                    Catch::Contains("running_return: expected 4 environments"));
}

}  // namespace
}  // namespace mtac::rl
