#pragma once
// Shared by the train-high and controller tests: tiny experts trained once per test binary, a
// tiny high-level config, a training call and a plane environment.

#include <catch2/catch.hpp>
#include <cmath>
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "env/evaluation_config.h"
#include "hrl/expert_set.h"
#include "hrl/high_policy_file.h"
#include "hrl/load_policy_driver.h"
#include "hrl/mtac_controller.h"
#include "policy/policy_driver.h"
#include "policy/policy_file.h"
#include "policy/policy_inference.h"
#include "rl/rollout_storage.h"
#include "sim/robot_model.h"
#include "stages/play_stage.h"
#include "stages/train_expert_stage.h"
#include "stages/train_high_stage.h"
#include "test_util.h"

namespace mtac::stages::fixtures {

using namespace mtac::stages;
using namespace mtac::policy;
using namespace mtac::hrl;

inline TrainExpertConfig TinyExpert(const std::string& name, uint64_t seed) {
  TrainExpertConfig c = mtac::config::LoadFromText<TrainExpertConfig>(R"(
seed: 3
sim: {urdf: )" + std::string(MTAC_SOURCE_DIR) + R"(/configs/robots/anymal_c.urdf}
env:
  num_envs: 4
  episode_length_s: 0.3
  terrain: {file: plane, curriculum: false}
ppo:
  num_steps_per_env: 4
  num_mini_batches: 2
  actor_hidden_dims: [16]
  critic_hidden_dims: [16]
train: {max_iterations: 1, save_interval: 1}
)",
                                                                      "tiny_expert.yaml");
  c.name = name;
  c.seed = seed;
  return c;
}

inline std::filesystem::path Train(const TrainExpertConfig& c, const std::filesystem::path& out) {
  TrainExpertOptions o;
  o.out = out;
  o.quiet = true;
  RunTrainExpert(c, mtac::config::ToYaml(c), o);
  return out;
}

// Tiny experts written once per test run.
struct TinyExperts {
  mtac::testing::TempDir dir{"train_high_experts"};
  std::filesystem::path a, b, wide, other_sim;
  TinyExperts() {
    a = Train(TinyExpert("a", 3), dir / "a.h5");
    b = Train(TinyExpert("b", 4), dir / "b.h5");
    TrainExpertConfig wide_config = TinyExpert("wide", 5);
    wide_config.env.observations.measure_heights = true;  // 48 + 187 observations
    wide = Train(wide_config, dir / "wide.h5");
    TrainExpertConfig other = TinyExpert("other", 6);
    other.sim.dt_s = 0.004;  // another simulator setting
    other.sim.decimation = 5;
    other_sim = Train(other, dir / "other_sim.h5");
  }
};

inline const TinyExperts& Experts() {
  static const TinyExperts experts;
  return experts;
}

inline TrainHighConfig TinyHigh(const std::vector<std::filesystem::path>& experts, int iterations) {
  std::string list;
  for (const auto& e : experts) list += (list.empty() ? "" : ", ") + e.string();
  TrainHighConfig c = mtac::config::LoadFromText<TrainHighConfig>("experts: [" + list + "]" + R"(
seed: 7
controller: {d_min_s: 0.04, d_max_s: 0.12}
episodes:
  episode_length_s: 0.5
  goal_distance_m: 0.5
  terrain_files: [plane]
  num_envs_per_terrain: 4
ppo:
  num_steps_per_env: 3
  num_mini_batches: 2
  actor_hidden_dims: [8]
  critic_hidden_dims: [8]
train: {save_interval: 1}
)",
                                                                  "tiny_high.yaml");
  c.train.max_iterations = iterations;
  return c;
}

inline TrainHighSummary TrainHigh(const TrainHighConfig& c, const std::filesystem::path& out,
                                  bool resume, int threads = 2) {
  TrainHighOptions o;
  o.out = out;
  o.resume = resume;
  o.quiet = true;
  o.num_threads = threads;
  return RunTrainHigh(c, mtac::config::ToYaml(c), o);
}

template <class T>
inline std::vector<T> Read(const std::filesystem::path& path, const std::string& name) {
  return mtac::h5::Reader(path).ReadArray<T>(name).data;
}

// A plane environment for the experts' observation layout.
struct PlaneEnv {
  std::shared_ptr<const mtac::sim::RobotModel> model;
  std::unique_ptr<mtac::env::LocomotionEnv> env;
  PlaneEnv(const ExpertSet& experts, int n) {
    model = std::make_shared<const mtac::sim::RobotModel>(
        mtac::sim::LoadRobotModel(experts.low_level_config().sim));
    env = std::make_unique<mtac::env::LocomotionEnv>(
        mtac::env::EvaluationEnvConfig(experts.low_level_config().env, n, 5.0, "plane"), model,
        nullptr, 1, 1);
    env->Reset();
  }
};

}  // namespace mtac::stages::fixtures
