// mtac evaluate on tiny policies and smoke-sized evaluation rows: the per-trial table and the
// rollouts it writes, independence from the thread count, and bad sweeps failing before any trial.

#include "eval/evaluation_file.h"
#include "stages/evaluate_stage.h"
#include "stages/merge_eval_stage.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/hdf5_file.h"
#include "stages/terrain_stage.h"
#include "stages/train_expert_stage.h"
#include "test_util.h"

using namespace mtac::stages;
using namespace mtac::policy;
namespace fs = std::filesystem;

namespace {

// A one-iteration policy (it does not walk; the test is about the bookkeeping).
void TrainTinyPolicy(const fs::path& out, const std::string& name) {
  TrainExpertConfig c = mtac::config::LoadFromText<TrainExpertConfig>(
      "name: " + name + "\nsim: {urdf: " + std::string(MTAC_SOURCE_DIR) +
          "/configs/robots/anymal_c.urdf}\nenv: {num_envs: 2, terrain: {file: plane, curriculum: "
          "false}}\n"
          "ppo: {num_steps_per_env: 4, num_mini_batches: 1, actor_hidden_dims: [8], "
          "critic_hidden_dims: [8]}\n"
          "train: {max_iterations: 1}\n",
      name + ".yaml");
  TrainExpertOptions train;
  train.out = out;
  train.quiet = true;
  RunTrainExpert(c, mtac::config::ToYaml(c), train);
}

struct Fixture {
  mtac::testing::TempDir dir{"evaluate"};
  Fixture() {
    const fs::path src = MTAC_SOURCE_DIR;
    const auto rows =
        mtac::config::Load<mtac::terrain::TerrainConfig>({src / "configs/terrain/eval_rows.yaml",
                                                          src / "configs/profiles/smoke.yaml",
                                                          "terrain",
                                                          {}});
    RunTerrainStage(rows, mtac::config::ToYaml(rows), dir / "rows.h5", std::nullopt);
    const auto map =
        mtac::config::Load<mtac::terrain::TerrainConfig>({src / "configs/terrain/test_map.yaml",
                                                          src / "configs/profiles/smoke.yaml",
                                                          "terrain",
                                                          {}});
    RunTerrainStage(map, mtac::config::ToYaml(map), dir / "map.h5", std::nullopt);
    TrainTinyPolicy(dir / "stairs.h5", "stairs");
    TrainTinyPolicy(dir / "bumpy.h5", "bumpy");
    TrainTinyPolicy(dir / "generalist.h5", "generalist");
  }
  mtac::eval::SweepConfig Sweep() const {
    return mtac::config::LoadFromText<mtac::eval::SweepConfig>(
        "name: tiny\nseed: 3\npolicies:\n"
        "  - {name: expert, label: MTAC, file: '" +
            (dir / "{terrain}.h5").string() +
            "'}\n"
            "  - {name: generalist, label: Generalized PPO, file: '" +
            (dir / "generalist.h5").string() +
            "'}\n"
            "rows: {terrain_file: '" +
            (dir / "rows.h5").string() +
            "', policies: [expert, generalist], terrain_types: [stairs, bumpy], "
            "difficulty_scales: [0.5, 1.0], velocities_mps: [1.0], num_trials: 2}\n"
            "trial: {time_budget_factor: 0.05, rollout_stride_steps: 3}\n",
        "tiny_sweep.yaml");
  }
  // One cell of Sweep(): the generalist on bumpy rows at one difficulty.
  mtac::eval::SweepConfig OneCell(double difficulty_scale) const {
    auto sweep = Sweep();
    sweep.rows.policies = {"generalist"};
    sweep.rows.terrain_types = {"bumpy"};
    sweep.rows.difficulty_scales = {difficulty_scale};
    return sweep;
  }
};

}  // namespace

TEST_CASE("evaluate writes one row per trial and each trial's rollout", "[stages][evaluate]") {
  Fixture f;
  const auto sweep = f.Sweep();
  EvaluateOptions o;
  o.out = f.dir / "eval.h5";
  o.quiet = true;
  const EvaluateSummary s = RunEvaluate(sweep, mtac::config::ToYaml(sweep), o);
  // 2 policies x 2 types x 2 scales x 1 speed x 2 trials.
  REQUIRE(s.num_trials == 16);
  const auto r = mtac::h5::Reader::OpenArtifact(o.out, mtac::eval::kEvaluationSchema, 1);
  CHECK(r.ReadStrings("/policies/label") == std::vector<std::string>{"MTAC", "Generalized PPO"});
  const auto policy = r.ReadArray<int32_t>("/trials/policy").data;
  const auto type = r.ReadStrings("/trials/terrain_type");
  const auto file = r.ReadStrings("/trials/policy_file");
  const auto outcome = r.ReadStrings("/trials/outcome");
  const auto success = r.ReadArray<uint8_t>("/trials/success").data;
  const auto finish = r.ReadArray<double>("/trials/time_to_finish_s").data;
  const auto duration = r.ReadArray<double>("/trials/duration_s").data;
  const auto offset = r.ReadArray<int64_t>("/trials/rollout_offset").data;
  const auto length = r.ReadArray<int64_t>("/trials/rollout_length").data;
  const auto y0 = r.ReadArray<double>("/trials/start_y_offset_m").data;
  REQUIRE(policy.size() == 16);
  for (int i = 0; i < 16; ++i) {
    // Plan order: policy, type, scale, speed, trial; the expert file follows the terrain type.
    CHECK(policy[i] == i / 8);
    CHECK(type[i] == (i % 8 < 4 ? "stairs" : "bumpy"));
    if (policy[i] == 0) CHECK(fs::path(file[i]).filename() == type[i] + ".h5");
    CHECK(success[i] == (outcome[i] == "finished"));
    CHECK(std::isnan(finish[i]) == !success[i]);
    CHECK(length[i] >= 1);
    CHECK(length[i] <= static_cast<int64_t>(std::ceil(duration[i] / 0.02 / 3.0)) + 1);
    if (i > 0) CHECK(offset[i] == offset[i - 1] + length[i - 1]);
    // Both policies face the same starts.
    if (i < 8) CHECK(y0[i] == y0[i + 8]);
  }
  const auto t = r.ReadArray<float>("/rollouts/t_s");
  CHECK(static_cast<int64_t>(t.size()) == offset[15] + length[15]);
  CHECK(r.ReadArray<float>("/rollouts/joint_pos_rad").dims == std::vector<hsize_t>{t.size(), 12});
  CHECK(r.ReadArray<uint8_t>("/rollouts/foot_contact").dims == std::vector<hsize_t>{t.size(), 4});
  // Non-foot contact per merged body (13 for ANYmal C), named; forces are magnitudes.
  const auto body_force = r.ReadArray<float>("/rollouts/body_contact_force_N");
  CHECK(body_force.dims == std::vector<hsize_t>{t.size(), 13});
  CHECK(std::all_of(body_force.data.begin(), body_force.data.end(),
                    [](float F) { return std::isfinite(F) && F >= 0.0f; }));
  CHECK(r.ReadArray<float>("/rollouts/foot_contact_force_G").dims ==
        std::vector<hsize_t>{t.size(), 12});
  const auto body_names = r.GetStringsAttribute("/rollouts", "body_names");
  CHECK(body_names.size() == 13);
  CHECK(body_names[0] == "base");
  CHECK(r.ReadArray<int8_t>("/rollouts/active_expert").data[0] == -1);
  CHECK(r.GetDoubleAttribute("/rollouts", "dt_s") == Approx(0.06));
  // The first rollout sample is one step into the trial, at the course start.
  CHECK(t.data[0] == Approx(0.02f));
}

TEST_CASE("evaluate results do not depend on the thread count", "[stages][evaluate]") {
  Fixture f;
  const auto sweep = f.Sweep();
  EvaluateOptions o;
  o.quiet = true;
  o.num_threads = 1;
  o.out = f.dir / "one.h5";
  RunEvaluate(sweep, "", o);
  o.num_threads = 2;
  o.out = f.dir / "two.h5";
  RunEvaluate(sweep, "", o);
  const mtac::h5::Reader a(f.dir / "one.h5"), b(f.dir / "two.h5");
  CHECK(a.ReadArray<double>("/trials/distance_m").data ==
        b.ReadArray<double>("/trials/distance_m").data);
  CHECK(a.ReadArray<float>("/rollouts/joint_pos_rad").data ==
        b.ReadArray<float>("/rollouts/joint_pos_rad").data);
}

TEST_CASE("a trial's result does not depend on how many trials share its batch",
          "[stages][evaluate]") {
  Fixture f;
  EvaluateOptions o;
  o.quiet = true;
  auto sweep = f.OneCell(1.0);
  sweep.trial.time_budget_factor = 0.2;
  sweep.rows.num_trials = 1;
  o.out = f.dir / "alone.h5";
  RunEvaluate(sweep, "", o);
  sweep.rows.num_trials = 5;
  o.out = f.dir / "among.h5";
  RunEvaluate(sweep, "", o);
  const mtac::h5::Reader alone(f.dir / "alone.h5"), among(f.dir / "among.h5");
  const auto n0 = alone.ReadArray<int64_t>("/trials/rollout_length").data[0];
  const auto a = alone.ReadArray<float>("/rollouts/joint_pos_rad").data;
  const auto b = among.ReadArray<float>("/rollouts/joint_pos_rad").data;
  REQUIRE(static_cast<int64_t>(b.size()) >= n0 * 12);
  CHECK(std::vector<float>(a.begin(), a.begin() + n0 * 12) ==
        std::vector<float>(b.begin(), b.begin() + n0 * 12));
  CHECK(alone.ReadArray<double>("/trials/distance_m").data[0] ==
        among.ReadArray<double>("/trials/distance_m").data[0]);
}

TEST_CASE("in MuJoCo, evaluate runs the same trials and records the engine in its config",
          "[stages][evaluate][mjsim]") {
  Fixture f;
  auto sweep = f.Sweep();
  EvaluateOptions o;
  o.quiet = true;
  o.out = f.dir / "simbody.h5";
  RunEvaluate(sweep, mtac::config::ToYaml(sweep), o);
  sweep.trial.engine = "mujoco";
  const auto run = [&](int threads, const fs::path& out) {
    o.num_threads = threads;
    o.out = out;
    return RunEvaluate(sweep, mtac::config::ToYaml(sweep), o);
  };
  const EvaluateSummary s = run(1, f.dir / "mujoco1.h5");
  run(2, f.dir / "mujoco2.h5");
  REQUIRE(s.num_trials == 16);
  const mtac::h5::Reader a(f.dir / "simbody.h5"), m1(f.dir / "mujoco1.h5"),
      m2(f.dir / "mujoco2.h5");
  // The same trial plan: courses, starts, policy files.
  CHECK(a.ReadStrings("/trials/course_name") == m1.ReadStrings("/trials/course_name"));
  CHECK(a.ReadArray<double>("/trials/start_y_offset_m").data ==
        m1.ReadArray<double>("/trials/start_y_offset_m").data);
  CHECK(a.ReadStrings("/trials/policy_file") == m1.ReadStrings("/trials/policy_file"));
  // Another engine: other trajectories; independent of the thread count.
  CHECK(a.ReadArray<float>("/rollouts/joint_pos_rad").data !=
        m1.ReadArray<float>("/rollouts/joint_pos_rad").data);
  CHECK(m1.ReadArray<float>("/rollouts/joint_pos_rad").data ==
        m2.ReadArray<float>("/rollouts/joint_pos_rad").data);
  CHECK(m1.ReadArray<double>("/trials/distance_m").data ==
        m2.ReadArray<double>("/trials/distance_m").data);
  for (double d : m1.ReadArray<double>("/trials/distance_m").data) CHECK(std::isfinite(d));
  CHECK(m1.GetStringAttribute("/", "config_yaml").find("engine: \"mujoco\"") != std::string::npos);
  // MuJoCo's version and mtac's MuJoCo model version are recorded with the math libraries.
  CHECK(m1.GetStringAttribute("/", "math_environment").find("mtac model") != std::string::npos);
  CHECK(a.GetStringAttribute("/", "math_environment").find("mujoco") == std::string::npos);
  // The engine is part of the evaluation's identity: a Simbody file is not up to date for it.
  CHECK(mtac::eval::EvaluateHeader(sweep, mtac::config::ToYaml(sweep), "").config_yaml !=
        a.GetStringAttribute("/", "config_yaml"));
}

TEST_CASE("trial.contact_method plays every policy with one contact method, in either engine",
          "[stages][evaluate][mjsim]") {
  Fixture f;  // its tiny policies train with the default method: capsules as capsules
  auto sweep = f.OneCell(0.5);
  EvaluateOptions o;
  o.quiet = true;
  const auto run = [&](const fs::path& out) {
    o.out = out;
    RunEvaluate(sweep, mtac::config::ToYaml(sweep), o);
    return mtac::h5::Reader(out);
  };
  const auto own = run(f.dir / "own.h5");
  sweep.trial.contact_method.capsules = "segment";  // what the policies have: the same trials
  const auto segment = run(f.dir / "segment.h5");
  CHECK(own.ReadArray<float>("/rollouts/joint_pos_rad").data ==
        segment.ReadArray<float>("/rollouts/joint_pos_rad").data);
  // The override is part of the evaluation's identity; the default writes nothing.
  CHECK(own.GetStringAttribute("/", "config_yaml").find("contact_method") == std::string::npos);
  CHECK(segment.GetStringAttribute("/", "config_yaml").find("contact_method") != std::string::npos);
  // MuJoCo with sampled spheres needs a model with sampled spheres (MujocoPhysics refuses any
  // other), so this runs only if the override reached the trials' model.
  sweep.trial.engine = "mujoco";
  sweep.trial.contact_method.capsules = "sampled_spheres";
  const auto mujoco_spheres = run(f.dir / "mujoco_spheres.h5");
  CHECK(mujoco_spheres.ReadStrings("/trials/course_name") ==
        own.ReadStrings("/trials/course_name"));
  for (double d : mujoco_spheres.ReadArray<double>("/trials/distance_m").data)
    CHECK(std::isfinite(d));
  // Bad values are one-line errors naming the key.
  CHECK_THROWS_WITH(mtac::config::LoadFromText<mtac::eval::SweepConfig>(
                        "trial: {contact_method: {capsules: boxes}}\n", "bad_sweep.yaml"),
                    Catch::Matchers::Contains("bad_sweep.yaml: trial.contact_method.capsules"));
}

TEST_CASE("evaluate in shards plus merge-eval equals one evaluate, and bad merges are refused",
          "[stages][evaluate][shards]") {
  Fixture f;
  const auto sweep = f.Sweep();
  const std::string yaml = mtac::config::ToYaml(sweep);
  EvaluateOptions o;
  o.quiet = true;
  o.out = f.dir / "whole.h5";
  RunEvaluate(sweep, yaml, o);
  std::vector<fs::path> shards;
  for (int i = 0; i < 3; ++i) {
    o.shard_index = i;
    o.shard_count = 3;
    o.num_threads = 1 + i % 2;
    o.out = f.dir / ("shard" + std::to_string(i) + ".h5");
    const EvaluateSummary s = RunEvaluate(sweep, yaml, o);
    CHECK(s.num_trials == (i == 0 ? 6 : 5));  // 16 trials dealt 6, 5, 5
    shards.push_back(o.out);
  }
  MergeEvalOptions m;
  m.shards = {shards[2], shards[0], shards[1]};  // any order
  m.out = f.dir / "merged.h5";
  CHECK(RunMergeEval(m) == 16);
  const mtac::h5::Reader a(f.dir / "whole.h5"), b(m.out);
  for (const char* name : {"/trials/policy", "/trials/trial", "/trials/course"})
    CHECK(a.ReadArray<int32_t>(name).data == b.ReadArray<int32_t>(name).data);
  for (const char* name : {"/trials/distance_m", "/trials/duration_s", "/trials/time_to_finish_s",
                           "/trials/mean_abs_vx_error_mps", "/trials/mean_lin_vel_error_mps",
                           "/trials/start_y_offset_m"}) {
    const auto x = a.ReadArray<double>(name).data, y = b.ReadArray<double>(name).data;
    REQUIRE(x.size() == y.size());
    for (size_t k = 0; k < x.size(); ++k)
      CHECK((x[k] == y[k] || (std::isnan(x[k]) && std::isnan(y[k]))));
  }
  for (const char* name : {"/trials/outcome", "/trials/course_name", "/trials/policy_file"})
    CHECK(a.ReadStrings(name) == b.ReadStrings(name));
  CHECK(a.ReadArray<int64_t>("/trials/rollout_offset").data ==
        b.ReadArray<int64_t>("/trials/rollout_offset").data);
  for (const char* name :
       {"/rollouts/t_s", "/rollouts/p_GB_G", "/rollouts/joint_pos_rad",
        "/rollouts/joint_target_rad", "/rollouts/command", "/rollouts/body_contact_force_N"})
    CHECK(a.ReadArray<float>(name).data == b.ReadArray<float>(name).data);
  CHECK(a.ReadArray<uint8_t>("/rollouts/foot_contact").data ==
        b.ReadArray<uint8_t>("/rollouts/foot_contact").data);
  CHECK(a.ReadArray<int32_t>("/rollouts/active_expert").data ==
        b.ReadArray<int32_t>("/rollouts/active_expert").data);
  // The same identity: a merged file is up to date where the single run's would be.
  CHECK(a.GetStringAttribute("/", "fingerprint") == b.GetStringAttribute("/", "fingerprint"));
  CHECK(b.GetStringAttribute("/", "schema") == "mtac.evaluation");

  const auto fails_with = [&](std::vector<fs::path> in, const std::string& message) {
    INFO(message);
    m.shards = std::move(in);
    m.out = f.dir / "bad.h5";
    CHECK_THROWS_WITH(RunMergeEval(m), Catch::Contains(message));
    CHECK_FALSE(fs::exists(m.out));
  };
  fails_with({shards[0], shards[1]}, "shard 0 of 3, but 2 shard files were given");
  fails_with({shards[0], shards[1], shards[1]}, "shard index 1 is out of range or repeated");
  fails_with({shards[0], shards[1], f.dir / "whole.h5"},
             "schema is 'mtac.evaluation', expected 'mtac.evaluation_shard'");
  auto other = sweep;
  other.seed = 4;
  o.shard_index = 2;
  o.out = f.dir / "other2.h5";
  RunEvaluate(other, mtac::config::ToYaml(other), o);
  fails_with({shards[0], shards[1], o.out}, "a shard of another sweep than");
}

TEST_CASE("with look-ahead steering the logged command is the yaw rate the policy observed",
          "[stages][evaluate]") {
  Fixture f;
  EvaluateOptions o;
  o.quiet = true;
  auto sweep = f.OneCell(0.5);
  sweep.rows.num_trials = 4;
  sweep.trial.time_budget_factor = 0.1;
  sweep.trial.rollout_stride_steps = 1;
  sweep.trial.start_jitter_y_m = 0.5;
  sweep.trial.lookahead_m = 4.0;
  o.out = f.dir / "steered.h5";
  RunEvaluate(sweep, "", o);
  const mtac::h5::Reader r(o.out);
  const auto y0 = r.ReadArray<double>("/trials/start_y_offset_m").data;
  const auto offset = r.ReadArray<int64_t>("/trials/rollout_offset").data;
  const auto length = r.ReadArray<int64_t>("/trials/rollout_length").data;
  const auto command = r.ReadArray<float>("/rollouts/command").data;  // (samples x 3)
  for (size_t i = 0; i < y0.size(); ++i) {
    REQUIRE(length[i] >= 2);
    // Step 1 acts on the reset command (no yaw rate); step 2 on the heading controller's answer
    // to the first look-ahead target, which turns the robot back toward the centre line:
    // 0.5 * atan2(-y0, 4 m) with the robot still facing +x (the tiny policy hardly moves).
    CHECK(command[3 * offset[i] + 2] == 0.0f);
    const float yaw_rate = command[3 * (offset[i] + 1) + 2];
    CHECK(yaw_rate == Approx(0.5 * std::atan2(-y0[i], 4.0)).margin(0.02));
  }
}

TEST_CASE("a sweep naming a missing policy or terrain fails before any trial",
          "[stages][evaluate]") {
  Fixture f;
  EvaluateOptions o;
  o.quiet = true;
  o.out = f.dir / "bad.h5";
  auto sweep = f.Sweep();
  sweep.rows.terrain_types.push_back("steps");  // no steps.h5 expert
  CHECK_THROWS_WITH(RunEvaluate(sweep, "", o),
                    Catch::Contains("steps.h5 does not exist") && Catch::Contains("policies.file"));
  sweep = f.Sweep();
  sweep.rows.terrain_file = (f.dir / "missing_rows.h5").string();
  CHECK_THROWS_WITH(RunEvaluate(sweep, "", o), Catch::Contains("missing_rows.h5"));
  sweep = f.Sweep();
  sweep.rows.difficulty_scales = {0.7};
  CHECK_THROWS_WITH(
      RunEvaluate(sweep, "", o),
      Catch::Contains("no evaluation course of type 'stairs' at difficulty scale 0.7"));
  CHECK_FALSE(fs::exists(o.out));
}

TEST_CASE("a test-map-only sweep runs every policy on the map's courses", "[stages][evaluate]") {
  Fixture f;
  auto sweep = f.Sweep();
  sweep.rows.policies.clear();
  sweep.test_map.terrain_file = (f.dir / "map.h5").string();
  sweep.test_map.policies = {"generalist"};
  sweep.test_map.num_trials = 2;
  sweep.test_map.velocities_mps = {1.0};
  EvaluateOptions o;
  o.quiet = true;
  o.out = f.dir / "map_eval.h5";
  REQUIRE(RunEvaluate(sweep, "", o).num_trials == 2);
  const mtac::h5::Reader r(o.out);
  CHECK(r.ReadStrings("/trials/terrain_type") == std::vector<std::string>{"test_map", "test_map"});
  CHECK(std::isnan(r.ReadArray<double>("/trials/difficulty_scale").data[0]));
  // The inputs are the policy actually used and the map, not the unused rows.
  const auto inputs = r.GetStringsAttribute("/", "input_paths");
  REQUIRE(inputs.size() == 2);
  CHECK(fs::path(inputs[1]).filename() == "map.h5");
}

TEST_CASE("sweep configs reject unknown policy names", "[stages][evaluate]") {
  CHECK_THROWS_WITH(mtac::config::LoadFromText<mtac::eval::SweepConfig>(
                        "policies: [{name: a, file: a.h5}]\nrows: {policies: [a, b]}\n", "s.yaml"),
                    Catch::Contains("rows.policies[1]: 'b' is not one of the names in 'policies'"));
  CHECK_THROWS_WITH(mtac::config::LoadFromText<mtac::eval::SweepConfig>(
                        "policies: [{name: e, file: '{terrain}.h5'}]\nrows: {policies: [e]}\n"
                        "test_map: {policies: [e]}\n",
                        "s.yaml"),
                    Catch::Contains("test_map.policies[0]: 'e' has a per-terrain file"));
}
