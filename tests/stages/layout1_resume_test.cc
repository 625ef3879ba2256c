// Checkpoints written by the code before 2026-12-17 (state layout 1: per-robot scalars packed in
// unnamed matrix columns) resume bit for bit under today's code (layout 2, named datasets); the
// high-level one with its weights to float rounding (see there). The
// fixtures in tests/data/ were written by git d9af8e0 from the configs stored in them:
//   env_state_layout1.h5 (2 iterations) and env_state_layout1_3it.h5 (3, uninterrupted) of a
//   tiny expert; high_level_layout1.h5 (1) and high_level_layout1_2it.h5 (2) of a tiny
//   high-level controller over env_state_layout1.h5 and env_state_layout1_b.h5.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/config.h"
#include "core/hdf5_file.h"
#include "hrl/train_high_config.h"
#include "policy/train_expert_config.h"
#include "stages/train_expert_stage.h"
#include "stages/train_high_stage.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using mtac::h5::Reader;

template <class Config>
Config StoredConfig(const fs::path& file) {
  return mtac::config::LoadStoredConfig<Config>(Reader(file).GetStringAttribute("/", "config_yaml"),
                                                file.string());
}

void CheckSameFloats(const fs::path& a, const fs::path& b,
                     std::initializer_list<const char*> names) {
  const Reader ra(a), rb(b);
  for (const char* name : names) {
    INFO(name);
    REQUIRE(ra.Has(name));
    CHECK(ra.ReadArray<float>(name).data == rb.ReadArray<float>(name).data);
  }
}

}  // namespace

TEST_CASE("an expert checkpoint of layout 1 resumes bit for bit", "[stages][resume]") {
  mtac::testing::TempDir dir("layout1_expert");
  const mtac::testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);  // the configs' paths
  const fs::path resumed = dir / "resumed.h5";
  fs::copy_file("tests/data/env_state_layout1.h5", resumed);
  auto config = StoredConfig<mtac::policy::TrainExpertConfig>(resumed);
  config.train.max_iterations = 3;
  mtac::stages::TrainExpertOptions o;
  o.out = resumed;
  o.resume = true;
  o.quiet = true;
  o.num_threads = 2;
  mtac::stages::RunTrainExpert(config, mtac::config::ToYaml(config), o);
  const fs::path straight = "tests/data/env_state_layout1_3it.h5";
  CheckSameFloats(
      straight, resumed,
      {"/actor/layer_0/weight", "/actor/layer_1/bias", "/critic/layer_0/weight", "/policy/std",
       "/optimizer/exp_avg/actor/layer_0/weight", "/env_state/observations"});
  const Reader a(straight), b(resumed);
  CHECK(a.ReadArray<double>("/env_state/sim/q").data ==
        b.ReadArray<double>("/env_state/sim/q").data);
  CHECK(a.ReadArray<double>("/log/mean_step_reward").data ==
        b.ReadArray<double>("/log/mean_step_reward").data);
  CHECK(b.GetIntAttribute("/env_state", "layout_version") == 2);
}

TEST_CASE("a high-level checkpoint of layout 1 resumes on the same trajectory",
          "[stages][resume]") {
  mtac::testing::TempDir dir("layout1_high");
  const mtac::testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  const fs::path resumed = dir / "resumed.h5";
  fs::copy_file("tests/data/high_level_layout1.h5", resumed);
  auto config = StoredConfig<mtac::hrl::TrainHighConfig>(resumed);
  config.train.max_iterations = 2;
  mtac::stages::TrainHighOptions o;
  o.out = resumed;
  o.resume = true;
  o.quiet = true;
  o.num_threads = 2;
  mtac::stages::RunTrainHigh(config, mtac::config::ToYaml(config), o);
  const fs::path straight = "tests/data/high_level_layout1_2it.h5";
  const Reader a(straight), b(resumed);
  // What the robots did is the same bits: the decisions, episodes and the simulator state.
  CHECK(a.ReadArray<double>("/log/mean_return").data ==
        b.ReadArray<double>("/log/mean_return").data);
  CHECK(a.ReadArray<double>("/trainer_state/episode_return").data ==
        b.ReadArray<double>("/trainer_state/episode_return").data);
  CHECK(a.ReadArray<double>("/trainer_state/env_0/sim/q").data ==
        b.ReadArray<double>("/trainer_state/env_0/sim/q").data);
  CHECK(b.Has("/trainer_state/episode/start_x_m"));
  // The weights agree to float rounding, not to the bit: since 2026-12-18 the high-level
  // decisions are computed one robot at a time (hrl/high_level_trainer.h), which changed the last
  // bits of the means, values and log-probabilities the update reads. The fixtures are older.
  for (const char* name : {"/actor/layer_0/weight", "/critic/layer_0/weight", "/policy/std"}) {
    INFO(name);
    const auto x = a.ReadArray<float>(name).data, y = b.ReadArray<float>(name).data;
    REQUIRE(x.size() == y.size());
    double worst = 0.0;
    for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(double(x[i]) - y[i]));
    CHECK(worst < 1e-5);
  }
}
