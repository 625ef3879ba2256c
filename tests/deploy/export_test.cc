// mtac export (deploy/): the ONNX graphs compute mtac's own actions in a real runtime
// (onnxruntime-node), the contract parses back into the policy file's values, and the example
// consumer of docs/deployment.md builds mtac's observation and joint targets from a raw state.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/rng.h"
#include "deploy/deployment_contract.h"
#include "deploy/export_policy.h"
#include "deploy/onnx_mlp.h"
#include "env/observations.h"
#include "hrl/high_policy_file.h"
#include "onnx_runtime.h"
#include "policy/policy_file.h"
#include "policy/policy_inference.h"
#include "test_util.h"

namespace mtac::deploy {
namespace {

namespace fs = std::filesystem;
using testing::NumbersIn;
using testing::ReadFloats;
using testing::RunNode;
using testing::WriteFloats;

constexpr char kWalker[] = "tests/data/flat_walker.h5";
constexpr char kController[] = "tests/data/high_level_layout1.h5";

// The largest |onnxruntime - mtac| over `rows` observations of `actor`'s graph at `onnx`.
double MaxRuntimeError(const rl::ActorCritic& model, const fs::path& onnx,
                       const std::vector<float>& obs, const fs::path& scratch) {
  const int cols = model.actor().shape().input_size, outs = model.action_size();
  const int rows = static_cast<int>(obs.size()) / cols;
  std::vector<float> expected(static_cast<size_t>(rows) * outs);
  policy::PolicyInference inference(model, rows);
  inference.Act(obs.data(), rows, expected.data());
  WriteFloats(scratch / "in.f32", obs);
  RunNode("run_onnx.mjs",
          "'" + onnx.string() + "' '" + (scratch / "in.f32").string() + "' '" +
              (scratch / "out.f32").string() + "'",
          scratch);
  const std::vector<float> got = ReadFloats(scratch / "out.f32");
  REQUIRE(got.size() == expected.size());
  double worst = 0.0;
  for (size_t i = 0; i < got.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(got[i]) - expected[i]));
  return worst;
}

std::vector<float> RandomObservations(int rows, int cols, double range, uint64_t seed) {
  Rng rng = MakeRng(seed, "export_test_observations");
  std::vector<float> obs(static_cast<size_t>(rows) * cols);
  for (float& v : obs) v = static_cast<float>(rng.Uniform(-range, range));
  return obs;
}

KeyValues Metadata(const onnx::ModelProto& model) {
  KeyValues kv;
  for (const auto& p : model.metadata_props()) kv.push_back({p.key(), p.value()});
  return kv;
}

TEST_CASE("an exported expert computes mtac's actions in onnxruntime to 1e-5", "[deploy]") {
  testing::RequireOnnxRuntime();
  const testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  testing::TempDir dir("export_expert");
  const auto files = ExportPolicy(kWalker, dir / "walker.onnx");
  REQUIRE(files.size() == 2);
  const policy::LoadedPolicy p = policy::LoadPolicy(kWalker);
  // 300 random rows over the clip range a walking robot sees, and the policy's own last
  // observations of its training robots.
  std::vector<float> obs = RandomObservations(300, p.observation_size, 3.0, 1);
  const auto stored = h5::Reader(kWalker).ReadArray<float>("/env_state/observations").data;
  obs.insert(obs.end(), stored.begin(), stored.end());
  const double error = MaxRuntimeError(*p.model, dir / "walker.onnx", obs, dir.path());
  CHECK(error < 1e-5);
  std::printf("export round trip: max |onnxruntime - mtac| = %.3g over %zu rows\n", error,
              obs.size() / p.observation_size);
  // The graph: obs [batch, 48] -> actions [batch, 12], Gemm + Elu, opset 17.
  const onnx::ModelProto model = ReadOnnxModel((dir / "walker.onnx").string());
  CHECK(model.opset_import(0).version() == kOnnxOpset);
  REQUIRE(model.graph().input_size() == 1);
  CHECK(model.graph().input(0).name() == "obs");
  CHECK(model.graph().input(0).type().tensor_type().shape().dim(0).dim_param() == "batch");
  CHECK(model.graph().input(0).type().tensor_type().shape().dim(1).dim_value() == 48);
  CHECK(model.graph().output(0).name() == "actions");
  CHECK(model.graph().output(0).type().tensor_type().shape().dim(1).dim_value() == 12);
  std::string ops;
  for (const auto& node : model.graph().node()) ops += node.op_type() + " ";
  const int hidden = static_cast<int>(p.config.ppo.actor_hidden_dims.size());
  std::string expected_ops;
  for (int l = 0; l < hidden; ++l) expected_ops += "Gemm Elu ";
  CHECK(ops == expected_ops + "Gemm ");
}

TEST_CASE("the contract in the metadata and the sidecar holds the policy file's values",
          "[deploy]") {
  const testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  testing::TempDir dir("export_contract");
  ExportPolicy(kWalker, dir / "walker.onnx");
  const policy::LoadedPolicy p = policy::LoadPolicy(kWalker);
  const onnx::ModelProto model = ReadOnnxModel((dir / "walker.onnx").string());
  const DeploymentContract c = FromKeyValues(Metadata(model), "walker.onnx");
  CHECK(c.policy_name == p.config.name);
  CHECK(c.policy_kind == "low_level");
  CHECK(c.policy_fingerprint == h5::Reader(kWalker).GetStringAttribute("/", "fingerprint"));
  CHECK(c.policy_iteration == p.iteration);
  CHECK(c.observation_size == 48);
  CHECK(c.action_size == 12);
  CHECK(c.joint_names == p.config.sim.joint_names);
  CHECK(c.default_joint_pos_rad == p.config.sim.default_joint_pos_rad);
  CHECK(c.joint_stiffness_Nm_per_rad == std::vector<double>(12, p.config.sim.kp_Nm_per_rad));
  CHECK(c.joint_damping_Nms_per_rad == std::vector<double>(12, p.config.sim.kd_Nms_per_rad));
  CHECK(c.torque_limit_Nm == p.config.sim.torque_limit_Nm);
  CHECK(c.action_scale == p.config.sim.action_scale);
  CHECK(c.action_clip == p.config.env.clip_actions);
  CHECK(c.observation_clip == p.config.env.observations.clip_observations);
  CHECK(c.control_period_s == Approx(0.02));
  CHECK(c.physics_dt_s == p.config.sim.dt_s);
  CHECK(c.decimation == p.config.sim.decimation);
  // legged_gym's scales (docs/previous_work.md, section 2.2), by hand: lin_vel 2, ang_vel 0.25,
  // gravity 1, commands (2, 2, 0.25), dof_pos 1, dof_vel 0.05, actions 1.
  std::vector<double> scale = {2, 2, 2, 0.25, 0.25, 0.25, 1, 1, 1, 2, 2, 0.25};
  scale.insert(scale.end(), 12, 1.0);
  scale.insert(scale.end(), 12, 0.05);
  scale.insert(scale.end(), 12, 1.0);
  CHECK(c.observation_scale == scale);
  REQUIRE(c.observation_terms.size() == 7);
  CHECK(c.observation_terms[4].name == "joint_pos");
  CHECK(c.observation_terms[4].size == 12);
  // The sidecar, read by yaml-cpp: the same values, lists as sequences.
  const YAML::Node yaml = YAML::LoadFile((dir / "walker.yaml").string());
  CHECK(yaml["policy_fingerprint"].as<std::string>() == c.policy_fingerprint);
  CHECK(yaml["joint_names"].as<std::vector<std::string>>() == p.config.sim.joint_names);
  CHECK(yaml["default_joint_pos_rad"].as<std::vector<double>>() ==
        p.config.sim.default_joint_pos_rad);
  CHECK(yaml["observation_scale"].as<std::vector<double>>() == scale);
  CHECK(yaml["control_period_s"].as<double>() == Approx(0.02));
  CHECK(static_cast<int>(yaml.size()) == model.metadata_props_size());
}

TEST_CASE("the example consumer builds mtac's observation and joint targets from a raw state",
          "[deploy]") {
  testing::RequireOnnxRuntime();
  const testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  testing::TempDir dir("export_consumer");
  ExportPolicy(kWalker, dir / "walker.onnx");
  const policy::LoadedPolicy p = policy::LoadPolicy(kWalker);
  const sim::SimConfig& sim = p.config.sim;
  env::ObservationConfig obs_config = p.config.env.observations;
  obs_config.noise.add_noise = false;  // a deployed robot reads its sensors as they are
  Rng rng = MakeRng(5, "export_test_states");
  const int states = 40, n = 12;
  std::vector<float> obs(static_cast<size_t>(states) * 48);
  std::vector<std::vector<double>> q(states), qd(states);
  std::string json = "[";
  for (int s = 0; s < states; ++s) {
    env::ProprioceptiveInputs in;
    for (int k = 0; k < 3; ++k) in.v_GB_B[k] = rng.Uniform(-1.5, 1.5);
    for (int k = 0; k < 3; ++k) in.w_GB_B[k] = rng.Uniform(-1.0, 1.0);
    in.g_B = Eigen::Vector3d(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3), -1.0).normalized();
    in.command = {rng.Uniform(-1, 1), rng.Uniform(-0.5, 0.5), rng.Uniform(-1, 1)};
    std::vector<double> rel(n);
    std::vector<float> last(n);
    q[s].resize(n), qd[s].resize(n);
    for (int j = 0; j < n; ++j) {
      q[s][j] = sim.default_joint_pos_rad[j] + rng.Uniform(-0.4, 0.4);
      rel[j] = q[s][j] - sim.default_joint_pos_rad[j];
      qd[s][j] = rng.Uniform(-6, 6);
      last[j] = static_cast<float>(rng.Uniform(-1, 1));
    }
    in.joint_pos_minus_default_rad = rel;
    in.joint_vel_rad_per_s = qd[s];
    in.last_action = last;
    Rng unused = MakeRng(0, "unused");
    env::WriteProprioceptiveObservation(obs_config, in, unused,
                                        std::span<float>(obs).subspan(s * 48, 48));
    const auto list = [](auto begin, auto end) {
      std::string t = "[";
      char buf[40];
      for (auto it = begin; it != end; ++it) {
        std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(*it));
        if (t.size() > 1) t += ',';
        t += buf;
      }
      return t + "]";
    };
    const Eigen::Vector3d cmd(in.command.lin_vel_x_mps, in.command.lin_vel_y_mps,
                              in.command.ang_vel_yaw_rad_per_s);
    if (s) json += ',';
    json += "{\"v_B\":" + list(in.v_GB_B.data(), in.v_GB_B.data() + 3) +
            ",\"w_B\":" + list(in.w_GB_B.data(), in.w_GB_B.data() + 3) +
            ",\"g_B\":" + list(in.g_B.data(), in.g_B.data() + 3) +
            ",\"command\":" + list(cmd.data(), cmd.data() + 3) +
            ",\"q\":" + list(q[s].begin(), q[s].end()) +
            ",\"qd\":" + list(qd[s].begin(), qd[s].end()) +
            ",\"last_action\":" + list(last.begin(), last.end()) + "}";
  }
  testing::WriteText(dir / "states.json", json + "]");
  std::vector<float> actions(static_cast<size_t>(states) * n);
  policy::PolicyInference inference(*p.model, states);
  inference.Act(obs.data(), states, actions.data());
  const std::vector<double> got = NumbersIn(
      RunNode("example_consumer.mjs",
              "'" + (dir / "walker.onnx").string() + "' '" + (dir / "states.json").string() + "'",
              dir.path()));
  REQUIRE(got.size() == static_cast<size_t>(states) * 3 * n);
  double action_error = 0.0, target_error = 0.0, tau_error = 0.0;
  for (int s = 0; s < states; ++s)
    for (int j = 0; j < n; ++j) {
      const double a = actions[s * n + j];
      const double target = sim.default_joint_pos_rad[j] + sim.action_scale * a;
      const double tau =
          std::clamp(sim.kp_Nm_per_rad * (target - q[s][j]) - sim.kd_Nms_per_rad * qd[s][j],
                     -sim.torque_limit_Nm, sim.torque_limit_Nm);
      const double* row = &got[static_cast<size_t>(s) * 3 * n];
      action_error = std::max(action_error, std::abs(row[j] - a));
      target_error = std::max(target_error, std::abs(row[n + j] - target));
      tau_error = std::max(tau_error, std::abs(row[2 * n + j] - tau));
    }
  CHECK(action_error < 1e-5);
  CHECK(target_error < 1e-5);
  CHECK(tau_error < 1e-3);  // Kp (80) x the action's 1e-5
}

TEST_CASE("the MTAC controller exports as its high-level graph, each expert and a manifest",
          "[deploy]") {
  testing::RequireOnnxRuntime();
  const testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  testing::TempDir dir("export_controller");
  const auto files = ExportPolicy(kController, dir / "mtac.onnx");
  const hrl::LoadedHighPolicy h = hrl::LoadHighPolicy(kController);
  CHECK(files.size() == 2 + 2 * static_cast<size_t>(h.experts->size()));
  const onnx::ModelProto model = ReadOnnxModel((dir / "mtac.onnx").string());
  const KeyValues kv = Metadata(model);
  const auto value = [&](const std::string& key) {
    for (const auto& e : kv)
      if (e.key == key) return e.value;
    FAIL("metadata key " << key << " missing");
    return std::string();
  };
  CHECK(value("policy_kind") == "high_level");
  CHECK(value("selector") == h.config.controller.selector);
  CHECK(value("expert_names") == JoinNames(h.experts->names));
  CHECK(std::stoi(value("observation_size")) == h.observation_size);
  const YAML::Node manifest = YAML::LoadFile((dir / "mtac.yaml").string());
  const auto expert_files = manifest["expert_files"].as<std::vector<std::string>>();
  REQUIRE(static_cast<int>(expert_files.size()) == h.experts->size());
  for (int k = 0; k < h.experts->size(); ++k) {
    const fs::path expert = dir / expert_files[k];
    REQUIRE(fs::exists(expert));
    const DeploymentContract c = FromKeyValues(Metadata(ReadOnnxModel(expert.string())), "x");
    CHECK(c.policy_fingerprint ==
          h5::Reader(h.experts->paths[k]).GetStringAttribute("/", "fingerprint"));
    CHECK(MaxRuntimeError(*h.experts->policies[k].model, expert,
                          RandomObservations(50, c.observation_size, 3.0, 10 + k),
                          dir.path()) < 1e-5);
  }
  CHECK(MaxRuntimeError(*h.model, dir / "mtac.onnx",
                        RandomObservations(200, h.observation_size, 3.0, 3), dir.path()) < 1e-5);
}

TEST_CASE("export refuses a policy whose observation size its config does not describe",
          "[deploy]") {
  const testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);
  policy::LoadedPolicy p = policy::LoadPolicy(kWalker);
  p.config.env.observations.measure_heights = true;  // 48 + 187 values expected
  CHECK_THROWS_WITH(MakeContract(p.config, p.observation_size, p.action_size, "f", 1),
                    "export: the policy reads 48 observation values but its config describes "
                    "235");
  CHECK_THROWS_WITH(ExportPolicy(kWalker, "walker.txt"),
                    "export: --out walker.txt: expected a file name ending in .onnx");
  KeyValues kv = ToKeyValues(MakeContract(p.config, 235, 12, "f", 1));
  for (auto& e : kv)
    if (e.key == "action_scale") e.value = "half";
  CHECK_THROWS_WITH(FromKeyValues(kv, "m.onnx"),
                    "m.onnx: metadata key action_scale: expected a number, got 'half'");
}

}  // namespace
}  // namespace mtac::deploy
