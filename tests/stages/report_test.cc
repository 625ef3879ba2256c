// mtac report on a small synthetic evaluation file: every table, figure and the README written,
// table rows matching the trial counts, and bad input failing with one error and no output.

#include "stages/report_stage.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "core/config.h"
#include "core/config_recipe.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "csv_reader.h"
#include "policy/policy_file.h"
#include "policy/train_expert_config.h"
#include "report/report_data.h"
#include "report/results_table.h"
#include "test_util.h"

using namespace mtac;
using namespace mtac::stages;
using namespace mtac::policy;
using namespace mtac::report;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A policy file with what the report reads: provenance, name, iteration and a training log.
void WriteFakePolicy(const std::filesystem::path& path, const std::string& name,
                     const ConfigRecipe* recipe = nullptr) {
  TrainExpertConfig config;
  config.name = name;
  config.env.num_envs = 512;
  config.train.max_iterations = 750;
  h5::Writer w(path);
  ArtifactHeader header;
  header.schema = kPolicySchema;
  header.schema_version = kPolicySchemaVersion;
  header.stage = "train-expert";
  header.config_yaml = config::ToYaml(config);
  header.seed = 7;
  WriteProvenance(w, header);
  w.SetAttribute("/", "name", name);
  if (recipe) WriteConfigRecipe(w, *recipe);
  w.WriteScalar<int64_t>("/progress/iteration", 3);
  for (const char* column : {"iteration", "mean_step_reward", "lin_vel_error_mps",
                             "yaw_rate_error_rad_per_s", "terrain_level", "mean_episode_length",
                             "fall_rate", "mean_swing_time_s", "reward_feet_air_time"})
    w.WriteArray<double>(std::string("/log/") + column, {0.0, 1.0, 2.0});
  w.Commit();
}

struct TrialSpec {
  int policy;
  const char* terrain;
  double scale;
  double velocity;
  int trial;
  bool success;
  const char* outcome;
};

// stairs: the expert (MTAC) 2 trials at 50 % and 3 at 100 %, the generalist 2 at 100 %; test map:
// the generalist 2 trials, MTAC with experts 2 trials. 5 rollout samples per trial.
const std::vector<TrialSpec> kTrials = {
    {0, "stairs", 0.5, 0.75, 0, true, "finished"},  {0, "stairs", 0.5, 0.75, 1, true, "finished"},
    {0, "stairs", 1.0, 0.75, 0, true, "finished"},  {0, "stairs", 1.0, 0.75, 1, false, "fell"},
    {0, "stairs", 1.0, 0.75, 2, true, "finished"},  {1, "stairs", 1.0, 0.75, 0, false, "fell"},
    {1, "stairs", 1.0, 0.75, 1, false, "stuck"},    {1, "test_map", kNaN, 1.0, 0, true, "finished"},
    {1, "test_map", kNaN, 1.0, 1, false, "fell"},   {2, "test_map", kNaN, 1.0, 0, true, "finished"},
    {2, "test_map", kNaN, 1.0, 1, true, "finished"}};
constexpr int kSamples = 5;

struct FileOptions {
  std::string schema = "mtac.evaluation";
  std::string skip = "";                             // a dataset left out
  std::function<void(h5::Writer&)> extra = nullptr;  // written after the rest
  std::string config_yaml = "name: tiny\nrows: {num_trials: 3}\n";
  std::vector<bool> success = {};  // per trial of kTrials; empty: kTrials' own
  uint64_t seed = 5;
};

void WriteEvaluation(const testing::TempDir& dir, const std::filesystem::path& path,
                     const FileOptions& o = {}) {
  WriteFakePolicy(dir / "stairs.h5", "stairs");
  const ConfigRecipe recipe{"quick", {"train.max_iterations=750", "seed=2"}};
  WriteFakePolicy(dir / "generalist.h5", "generalist", &recipe);
  h5::Writer w(path);
  ArtifactHeader header;
  header.schema = o.schema;
  header.stage = "evaluate";
  header.config_yaml = o.config_yaml;
  header.seed = o.seed;
  WriteProvenance(w, header);
  w.SetAttribute(
      "/", "input_paths",
      std::vector<std::string>{(dir / "stairs.h5").string(), (dir / "generalist.h5").string(),
                               (dir / "missing.h5").string()});
  w.SetAttribute("/", "name", "tiny");
  const auto strings = [&](const std::string& name, const std::vector<std::string>& values) {
    if (name != o.skip) w.WriteStrings(name, values);
  };
  const auto array = [&](const std::string& name, const auto& values) {
    if (name != o.skip) w.WriteArray(name, values);
  };
  strings("/policies/name", {"expert", "generalist", "mtac"});
  strings("/policies/label", {"MTAC", "Generalized PPO", "MTAC (integrated)"});
  strings("/policies/file_pattern", {(dir / "{terrain}.h5").string(),
                                     (dir / "generalist.h5").string(), (dir / "mtac.h5").string()});
  std::vector<int32_t> policy, trial, course;
  std::vector<std::string> terrain, course_name, policy_file, outcome;
  std::vector<double> scale, velocity, time, duration, distance, vx, vy, yaw, lin;
  std::vector<uint8_t> success;
  std::vector<int64_t> offset, length;
  for (size_t i = 0; i < kTrials.size(); ++i) {
    const TrialSpec& t = kTrials[i];
    policy.push_back(t.policy);
    terrain.push_back(t.terrain);
    scale.push_back(t.scale);
    velocity.push_back(t.velocity);
    trial.push_back(t.trial);
    course.push_back(t.trial);
    course_name.push_back(std::string(t.terrain) + "_" + std::to_string(t.trial));
    policy_file.push_back(t.policy == 0   ? (dir / "stairs.h5").string()
                          : t.policy == 1 ? (dir / "generalist.h5").string()
                                          : (dir / "mtac.h5").string());
    success.push_back((o.success.empty() ? t.success : o.success[i]) ? 1 : 0);
    outcome.push_back(t.outcome);
    time.push_back(t.success ? 10.0 + t.trial : kNaN);
    duration.push_back(12.0);
    distance.push_back(t.success ? 8.0 : 3.0);
    vx.push_back(0.1);
    vy.push_back(0.05);
    yaw.push_back(0.2);
    lin.push_back(0.12);
    offset.push_back(static_cast<int64_t>(i) * kSamples);
    length.push_back(kSamples);
  }
  array("/trials/policy", policy);
  strings("/trials/terrain_type", terrain);
  array("/trials/difficulty_scale", scale);
  array("/trials/velocity_mps", velocity);
  array("/trials/trial", trial);
  array("/trials/course", course);
  strings("/trials/course_name", course_name);
  strings("/trials/policy_file", policy_file);
  array("/trials/success", success);
  strings("/trials/outcome", outcome);
  array("/trials/time_to_finish_s", time);
  array("/trials/duration_s", duration);
  array("/trials/distance_m", distance);
  array("/trials/mean_abs_vx_error_mps", vx);
  array("/trials/mean_abs_vy_mps", vy);
  array("/trials/mean_abs_yaw_rate_error_rad_per_s", yaw);
  array("/trials/mean_lin_vel_error_mps", lin);
  array("/trials/rollout_offset", offset);
  array("/trials/rollout_length", length);

  const hsize_t s = kTrials.size() * kSamples;
  std::vector<float> t_s, xyz(3 * s), joints(12 * s), targets(12 * s);
  // active_expert and terrain_family are int8 in the file; int32 here reads back the same.
  std::vector<int32_t> expert, family;
  for (size_t i = 0; i < kTrials.size(); ++i)
    for (int k = 0; k < kSamples; ++k) {
      t_s.push_back(0.02f * static_cast<float>(k));
      const bool with_experts = kTrials[i].policy == 2;
      // Families per sample: stairs, stairs, bumpy, bumpy, outside.
      family.push_back(k < 2 ? 0 : k < 4 ? 1 : -1);
      // Experts: stairs, stairs, bumpy, stairs, steps: stairs 100 % on stairs, 50/50 on bumpy.
      const int experts[kSamples] = {0, 0, 1, 0, 2};
      expert.push_back(with_experts ? experts[k] : -1);
    }
  for (size_t k = 0; k < 12 * s; ++k) {
    joints[k] = 0.01f * static_cast<float>(k % 12);
    targets[k] = joints[k] + 0.05f;
  }
  w.CreateGroup("/rollouts");
  array("/rollouts/t_s", t_s);
  for (const char* name : {"p_GB_G", "rpy_GB_rad", "v_GB_B", "w_GB_B", "command"})
    if (o.skip != std::string("/rollouts/") + name)
      w.WriteArray(std::string("/rollouts/") + name, xyz.data(), {s, 3});
  if (o.skip != "/rollouts/joint_pos_rad")
    w.WriteArray("/rollouts/joint_pos_rad", joints.data(), {s, 12});
  w.WriteArray("/rollouts/joint_target_rad", targets.data(), {s, 12});
  std::vector<uint8_t> contact(4 * s, 1);
  w.WriteArray("/rollouts/foot_contact", contact.data(), {s, 4});
  array("/rollouts/active_expert", expert);
  array("/rollouts/terrain_family", family);
  w.SetAttribute("/rollouts", "dt_s", 0.02);
  w.SetAttribute(
      "/rollouts", "joint_names",
      std::vector<std::string>{"LF_HAA", "LF_HFE", "LF_KFE", "RF_HAA", "RF_HFE", "RF_KFE", "LH_HAA",
                               "LH_HFE", "LH_KFE", "RH_HAA", "RH_HFE", "RH_KFE"});
  w.SetAttribute("/rollouts", "foot_names", std::vector<std::string>{"LF", "RF", "LH", "RH"});
  w.SetAttribute("/rollouts", "terrain_family_names", std::vector<std::string>{"stairs", "bumpy"});
  w.SetAttribute("/rollouts", "expert_names", std::vector<std::string>{"stairs", "bumpy", "steps"});
  if (o.extra) o.extra(w);
  w.Commit();
}

ReportOptions Options(const testing::TempDir& dir) {
  ReportOptions o;
  o.in = dir / "eval.h5";
  o.out = dir / "report";
  o.paper = std::string(MTAC_SOURCE_DIR) + "/configs/paper_results.yaml";
  o.profiles_dir = std::string(MTAC_SOURCE_DIR) + "/configs/profiles";
  return o;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

}  // namespace

TEST_CASE("report writes the tables, figures and README of an evaluation", "[stages][report]") {
  testing::TempDir dir("report");
  const ReportOptions o = Options(dir);
  WriteEvaluation(dir, o.in);
  const ReportSummary s = RunReport(o);
  CHECK(s.num_trials == 11);
  CHECK(s.num_cells == 5);
  for (const char* name :
       {"README.md", "table_stairs.md", "table_stairs.tex", "table_stairs.csv", "table_test_map.md",
        "table_test_map.tex", "table_test_map.csv", "completion_rates.csv", "completion_stairs.png",
        "completion_test_map.png", "tracking_expert_stairs.png", "joints_expert_stairs.png",
        "tracking_generalist_stairs.png", "tracking_generalist_test_map.png",
        "tracking_mtac_test_map.png", "joints_mtac_test_map.png", "training_curves.png"}) {
    INFO(name);
    CHECK(std::filesystem::exists(o.out / name));
  }
  CHECK(s.files.back() == o.out / "README.md");
  for (const auto& entry : std::filesystem::directory_iterator(o.out))
    CHECK(entry.path().extension() != ".tmp");
  CHECK_FALSE(std::filesystem::exists(o.out / "table_bumpy.md"));  // no bumpy trials

  // Stairs: the paper's row order; our counts beside the paper's values; paper rows not run.
  const std::string md = testing::ReadText(o.out / "table_stairs.md");
  const auto lines = Lines(md);
  std::vector<std::string> rows;
  for (const auto& line : lines)
    if (line.rfind("| MTAC", 0) == 0 || line.rfind("| Generalized PPO", 0) == 0)
      rows.push_back(line);
  REQUIRE(rows.size() == 8);  // Table I has 8 rows
  CHECK(rows[0] ==
        "| MTAC | Stairs | 50% | 0.75 | 100% | [34%, 100%] | 2 | 100% | 10.5 | 0 | 0 | 0 | 8.00 |");
  CHECK(rows[1] ==
        "| Generalized PPO | Stairs | 50% | 0.75 | not run | - | 0 | 50% | - | - | - | - | - |");
  CHECK(rows[2] ==
        "| MTAC | Stairs | 100% | 0.75 | 67% | [21%, 94%] | 3 | 100% | 11.0 | 1 | 0 | 0 | 6.33 |");
  CHECK(
      rows[3] ==
      "| Generalized PPO | Stairs | 100% | 0.75 | 0% | [0%, 66%] | 2 | 30% | - | 1 | 1 | 0 | 3.00 "
      "|");
  CHECK(rows[7] ==
        "| Generalized PPO | Stairs | 100% | 1.75 | not run | - | 0 | 13% | - | - | - | - | - |");

  // The CSV holds the same cells as the Markdown.
  const auto csv = testing::ReadCsvRecords(testing::ReadText(o.out / "table_stairs.csv"));
  REQUIRE(csv.size() == 1 + 8);
  CHECK(csv[0][4] == "C.R.");
  CHECK(csv[3][5] == "[21%, 94%]");
  CHECK(csv[3][6] == "3");
  const std::string tex = testing::ReadText(o.out / "table_stairs.tex");
  CHECK(tex.find("MTAC & Stairs & 100\\% & 0.75 & 67\\% & [21\\%, 94\\%] & 3 & 100\\%") !=
        std::string::npos);

  // Test map: per policy, with the experts' shares of time per terrain family.
  const std::string map = testing::ReadText(o.out / "table_test_map.md");
  CHECK(map.find("| Generalized PPO | held-out | 1.00 | 50% | [9%, 91%] | 2 | 10.0 | 0.100 | "
                 "0.200 | 1 | 0 | 5.50 | - | - | not reported |") != std::string::npos);
  CHECK(map.find("| MTAC (integrated) | held-out | 1.00 | 100% | [34%, 100%] | 2 | 10.5 | 0.100 | "
                 "0.200 | 0 | 0 | 8.00 | stairs 100%, bumpy 0%, steps 0% | stairs 50%, bumpy 50%, "
                 "steps 0% | not reported |") != std::string::npos);

  // Raw numbers per cell.
  const auto raw = testing::ReadCsvRecords(testing::ReadText(o.out / "completion_rates.csv"));
  REQUIRE(raw.size() == 1 + 5);
  CHECK(raw[2][0] == "expert");
  CHECK(raw[2][5] == "3");
  CHECK(raw[2][6] == "2");
  CHECK(raw[2][10] == "1");

  // README: tables first, then figures, then how it was produced; notes for skipped files.
  const std::string readme = testing::ReadText(o.out / "README.md");
  const size_t tables = readme.find("## Tables");
  const size_t figures = readme.find("## Figures");
  const size_t how = readme.find("## How this was produced");
  CHECK(tables != std::string::npos);
  CHECK(tables < figures);
  CHECK(figures < how);
  CHECK(readme.find(rows[2]) != std::string::npos);
  // Paired comparisons: trial 0 only MTAC finished, trial 1 neither; trial 2 has no pair.
  CHECK(readme.find("| stairs | 100% | 0.75 | MTAC | Generalized PPO | 2 / 3 | 0 / 2 | 2 | 1 | 0 | "
                    "1 | tie (intervals overlap) |") != std::string::npos);
  CHECK(readme.find("| test map | held-out | 1.00 | Generalized PPO | MTAC (integrated) | 1 / 2 | "
                    "2 / 2 | 2 | 0 | 1 | 1 | tie (intervals overlap) |") != std::string::npos);
  CHECK(readme.find("Informative (the policies differ in what they finished): held-out at "
                    "1.00 m/s.") != std::string::npos);
  CHECK(readme.find(
            "![Stair pyramid completion rates (the paper's Table I)](completion_stairs.png)") !=
        std::string::npos);
  CHECK(readme.find("(tracking_expert_stairs.png)") != std::string::npos);
  CHECK(readme.find("(training_curves.png)") != std::string::npos);
  CHECK(readme.find("missing.h5`: file missing") != std::string::npos);
  CHECK(readme.find("mtac.h5`: file missing") != std::string::npos);
  // stairs.h5 has no recorded recipe (an older file): its profile is matched by budget.
  CHECK(readme.find("| quick (by budget) | 512 | 3 of 750 | 7 |") != std::string::npos);
  CHECK(readme.find("| quick, --set train.max_iterations=750, --set seed=2 | 512 | 3 of 750 |") !=
        std::string::npos);
  CHECK(readme.find("rows: {num_trials: 3}") != std::string::npos);
  // The representative stairs rollout of the expert: scale 1.0, lowest velocity, trial 0.
  CHECK(readme.find("MTAC (expert) on Stairs: difficulty 100%, 0.75 m/s, trial 0, course "
                    "stairs_0: finished") != std::string::npos);
}

TEST_CASE("report rejects bad input with one error and writes nothing", "[stages][report]") {
  testing::TempDir dir("report_bad");
  ReportOptions o = Options(dir);
  const auto fails_with = [&](const std::string& message) {
    INFO(message);
    CHECK_THROWS_WITH(RunReport(o), Catch::Contains(message));
    CHECK_FALSE(std::filesystem::exists(o.out));
  };
  fails_with(o.in.string() + ": file not found");

  WriteEvaluation(dir, o.in, {.skip = "/trials/outcome"});
  fails_with(o.in.string() + ": missing dataset /trials/outcome");

  WriteEvaluation(dir, o.in, {.skip = "/rollouts/joint_pos_rad"});
  fails_with(o.in.string() + ": missing dataset /rollouts/joint_pos_rad");

  WriteEvaluation(dir, o.in, {.schema = "mtac.policy", .skip = ""});
  fails_with("schema is 'mtac.policy', expected 'mtac.evaluation'");

  WriteEvaluation(dir, o.in, {.skip = "/trials/success", .extra = [](h5::Writer& w) {
                                w.WriteArray<uint8_t>("/trials/success", {1, 0});
                              }});
  fails_with("dataset /trials/success has 2 rows, expected 11 (as /trials/policy)");

  WriteEvaluation(dir, o.in, {.skip = "/trials/policy", .extra = [](h5::Writer& w) {
                                w.WriteArray<int32_t>("/trials/policy",
                                                      std::vector<int32_t>(11, 3));
                              }});
  fails_with("/trials row 0: policy 3 is not an index into the 3 entries of /policies");

  WriteEvaluation(dir, o.in);
  o.paper = dir / "paper.yaml";
  testing::WriteText(o.paper, "results:\n  - {table: 1, policy_label: MTAC, terrain: stairs}\n");
  fails_with(o.paper.string() + ": results[0].terrain: unknown key");
}

namespace {

// A `mtac play` file as the sim-to-sim tracking table reads it.
void WriteFakePlay(const std::filesystem::path& path, const std::filesystem::path& policy,
                   const std::string& engine, double vx, double error, int falls) {
  h5::Writer w(path);
  ArtifactHeader header;
  header.schema = "mtac.rollout";
  header.stage = "play";
  WriteProvenance(w, header);
  w.SetAttribute("/", "input_paths", std::vector<std::string>{policy.string()});
  w.SetAttribute("/", "engine", engine);
  w.SetAttribute("/", "command", std::vector<double>{vx, 0.0, 0.0});
  w.SetAttribute("/", "duration_s", 10.0);
  std::vector<uint8_t> fell(4, 0);
  for (int i = 0; i < falls; ++i) fell[i] = 1;
  w.WriteArray("/summary/fell", fell);
  // 5 steps of 4 episodes; episode e tracks with |v_x error| = error + 0.01 e while alive.
  std::vector<uint8_t> alive(5 * 4, 1);
  std::vector<double> v(5 * 4 * 3, 0.0), command(5 * 4 * 3, 0.0);
  for (int t = 0; t < 5; ++t)
    for (int e = 0; e < 4; ++e) {
      command[3 * (t * 4 + e)] = vx;
      v[3 * (t * 4 + e)] = vx - (error + 0.01 * e);
      if (e < falls && t >= 3) {  // a fallen episode's last steps are not live
        alive[t * 4 + e] = 0;
        v[3 * (t * 4 + e)] = 99.0;
      }
    }
  w.WriteArray("/rollout/alive", alive.data(), {5, 4});
  w.WriteArray("/rollout/v_GB_B", v.data(), {5, 4, 3});
  w.WriteArray("/rollout/command", command.data(), {5, 4, 3});
  w.WriteScalar("/summary/mean_abs_vx_error_mps", error + 0.015);
  w.WriteScalar("/summary/mean_lin_vel_error_mps", error + 0.05);
  w.Commit();
}

}  // namespace

TEST_CASE("report puts the same sweep's MuJoCo evaluation beside it, cell by cell",
          "[stages][report]") {
  testing::TempDir dir("report_sim_to_sim");
  ReportOptions o = Options(dir);
  WriteEvaluation(dir, o.in);
  // In MuJoCo: the expert's stairs 100 % trials all fail, the 50 % ones still finish.
  std::vector<bool> success;
  for (const TrialSpec& t : kTrials) success.push_back(t.success);
  success[2] = success[4] = false;
  o.sim_to_sim = dir / "mujoco.h5";
  WriteEvaluation(dir, o.sim_to_sim,
                  {.config_yaml = "name: tiny\ntrial: {engine: mujoco}\n", .success = success});
  WriteFakePlay(dir / "flat_simbody.h5", dir / "flat.h5", "simbody", 0.5, 0.11, 0);
  WriteFakePlay(dir / "flat_mujoco.h5", dir / "flat.h5", "mujoco", 0.5, 0.14, 1);
  o.tracking = {dir / "flat_simbody.h5", dir / "flat_mujoco.h5"};
  RunReport(o);
  const auto table = testing::ReadCsvRecords(testing::ReadText(o.out / "table_sim_to_sim.csv"));
  REQUIRE(table.size() == 1 + 5);  // header, 5 cells
  CHECK(table[0][4] == "Simbody");
  CHECK(table[0][5] == "MuJoCo");
  // The expert on stairs 100 %: 2 of 3 in Simbody, none in MuJoCo, the 2 discordant pairs.
  const auto& row = table[2];
  CHECK(row[0] == "MTAC (stairs.h5)");
  CHECK(row[2] == "100%");
  CHECK(row[4].rfind("2 / 3", 0) == 0);
  CHECK(row[5].rfind("0 / 3", 0) == 0);
  CHECK(row[6] == "3");
  CHECK(row[7] == "2");
  CHECK(row[8] == "0");
  CHECK(row[9] == "0.5");
  const auto tracking =
      testing::ReadCsvRecords(testing::ReadText(o.out / "table_sim_to_sim_tracking.csv"));
  REQUIRE(tracking.size() == 2);
  CHECK(tracking[1][1] == "0.50");
  // Episode means error + {0, 0.01, 0.02, 0.03}: mean error + 0.015, sample sd 0.01291, 95 % t
  // half width 3.182 x 0.01291 / 2 = 0.0205.
  CHECK(tracking[1][3] == "0.125 +- 0.021");
  CHECK(tracking[1][4] == "0.155 +- 0.021");
  CHECK(tracking[1][7] == "0, 1");
  const std::string readme = testing::ReadText(o.out / "README.md");
  CHECK(readme.find("## Sim-to-sim: Simbody and MuJoCo") != std::string::npos);
  CHECK(readme.find("--sim-to-sim " + o.sim_to_sim.string()) != std::string::npos);

  // Wrong inputs: one error naming the file, nothing written.
  const auto fails_with = [&](const std::string& message) {
    INFO(message);
    std::filesystem::remove_all(o.out);
    CHECK_THROWS_WITH(RunReport(o), Catch::Contains(message));
    CHECK_FALSE(std::filesystem::exists(o.out));
  };
  o.tracking = {dir / "flat_simbody.h5"};
  fails_with((dir / "flat_simbody.h5").string() +
             ": no mujoco run of the same policy and command to compare with");
  o.tracking.clear();
  o.sim_to_sim = o.in;
  fails_with(o.in.string() + ": its trials ran in simbody; expected mujoco");
  o.sim_to_sim = dir / "other.h5";
  WriteEvaluation(
      dir, o.sim_to_sim,
      {.config_yaml = "name: tiny\ntrial: {engine: mujoco}\n", .success = success, .seed = 9});
  fails_with("expected the same sweep as");
}
