// A perceptive policy driven by the actuator network (the previous work's setting) exports whole:
// its graph reads the 235 values in onnxruntime as mtac does, and its contract carries the scan
// grid, the scan's sampling and the actuator, read back by an independent YAML parser.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/rng.h"
#include "deploy/onnx_runtime.h"
#include "policy/policy_file.h"
#include "policy/policy_inference.h"
#include "test_util.h"

namespace {

void Run(const std::string& args, const mtac::testing::TempDir& dir) {
  const std::string command = "cd '" + std::string(MTAC_SOURCE_DIR) + "' && " + MTAC_BINARY + " " +
                              args + " >'" + (dir / "stdout").string() + "' 2>'" +
                              (dir / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  INFO(args << "\n" << mtac::testing::ReadText(dir / "stderr"));
  REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
}

TEST_CASE("a perceptive policy on the actuator network exports with its grid and its drive",
          "[cli][export]") {
  mtac::testing::RequireOnnxRuntime();
  mtac::testing::TempDir dir("export_perceptive");
  const std::string policy = (dir / "seeing.h5").string();
  Run("train-expert --config configs/experts/flat.yaml --profile smoke --set name=seeing"
      " --set env.observations.measure_heights=true --set sim.actuator.model=network --out '" +
          policy + "'",
      dir);
  Run("export --policy '" + policy + "' --out '" + (dir / "seeing.onnx").string() + "'", dir);
  const YAML::Node c = YAML::LoadFile((dir / "seeing.yaml").string());
  CHECK(c["observation_size"].as<int>() == 235);
  CHECK(c["observation_names"].as<std::vector<std::string>>().back() == "height_scan");
  CHECK(c["height_points_x_m"].size() == 17);
  CHECK(c["height_points_y_m"].size() == 11);
  CHECK(c["height_points_x_m"][0].as<double>() == -0.8);
  CHECK(c["height_sampling"].as<std::string>() == "lowest_of_three_vertices");
  CHECK(c["actuator_model"].as<std::string>() == "network");
  CHECK(c["actuator_network_sha256"].as<std::string>() ==
        "21e596737788d7328f28513643e88775a62ef60bf31bdbd0b8fc796928bdb135");
  // The graph against mtac's own inference, on random rows over the scan's range.
  const mtac::policy::LoadedPolicy p = mtac::policy::LoadPolicy(policy);
  REQUIRE(p.observation_size == 235);
  mtac::Rng rng = mtac::MakeRng(1, "export_perceptive_test");
  std::vector<float> obs(200 * 235);
  for (float& v : obs) v = static_cast<float>(rng.Uniform(-5.0, 5.0));
  std::vector<float> expected(200 * 12);
  mtac::policy::PolicyInference inference(*p.model, 200);
  inference.Act(obs.data(), 200, expected.data());
  mtac::testing::WriteFloats(dir / "in.f32", obs);
  std::string args;
  for (const char* name : {"seeing.onnx", "in.f32", "out.f32"})
    args += std::string(args.empty() ? "" : " ") + "'" + (dir / name).string() + "'";
  mtac::testing::RunNode("run_onnx.mjs", args, dir.path());
  const std::vector<float> got = mtac::testing::ReadFloats(dir / "out.f32");
  REQUIRE(got.size() == expected.size());
  double worst = 0.0;
  for (size_t i = 0; i < got.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(got[i]) - expected[i]));
  CHECK(worst < 1e-5);
}

}  // namespace
