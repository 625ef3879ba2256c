#include "cli/tool_commands.h"

#include <iostream>
#include <memory>

#include "bench/controller_bench.h"
#include "bench/nn_bench.h"
#include "bench/sim_bench.h"
#include "bench/train_bench.h"
#include "cli/config_options.h"
#include "cli/validators.h"
#include "core/config.h"
#include "policy/train_expert_config.h"
#include "sim/math_environment.h"
#include "sim/robot_info.h"

namespace mtac::cli {

void AddRobotInfoCommand(CLI::App& app) {
  auto urdf = std::make_shared<std::filesystem::path>();
  CLI::App* command = app.add_subcommand(
      "robot-info",
      "Print a URDF robot's bodies, joints, DOF order, total mass and standing height");
  command->add_option("--urdf", *urdf, "Robot description (URDF)")->required();
  command->callback([urdf] {
    const int status = sim::RunRobotInfo(*urdf, std::cout);
    if (status != 0) std::exit(status);
  });
}

void AddMathEnvCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "math-env",
      "Print the math libraries (BLAS, LAPACK, Simbody) this binary runs with, as artifacts "
      "record them");
  command->callback([] {
    const sim::MathEnvironment& env = sim::CurrentMathEnvironment();
    for (const sim::MathLibrary& lib : env.libraries)
      std::cout << lib.role << " " << lib.path << " sha256 " << lib.sha256 << "\n";
    std::cout << "simbody build " << env.simbody_build << "\n";
  });
}

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (results go to reports/benchmarks.md)");
  bench->require_subcommand(1);

  auto sim_options = std::make_shared<bench::SimBenchOptions>();
  CLI::App* sim = bench->add_subcommand("sim",
                                        "Simulator speed: us per physics and control step, 1 "
                                        "thread and all threads, memory per robot");
  sim->add_option("--threads", sim_options->threads,
                  "Threads for the multi-threaded run (0 = all cores)");
  sim->add_option("--robots", sim_options->num_robots, "Robots per timing run")
      ->check(CLI::PositiveNumber);
  sim->add_option("--seconds", sim_options->sim_seconds, "Simulated seconds per timing run")
      ->check(FiniteNumber())
      ->check(CLI::PositiveNumber);
  sim->add_option("--urdf", sim_options->urdf, "Robot description");
  sim->add_flag("--json", sim_options->json, "Print JSON");
  sim->add_flag("--mujoco", sim_options->mujoco,
                "Also time MuJoCo (the sim-to-sim engine) after Simbody on each terrain");
  sim->callback([sim_options] {
    if (const int status = bench::RunSimBench(*sim_options); status != 0) std::exit(status);
  });

  auto nn_options = std::make_shared<bench::NnBenchOptions>();
  CLI::App* nn = bench->add_subcommand(
      "nn",
      "Learner speed: rollout inference and PPO update samples/s, and the machine's GEMM rate");
  nn->add_option("--threads", nn_options->threads, "Threads for the multi-threaded run")
      ->check(CLI::Range(1, 256));
  nn->add_flag("--json", nn_options->json, "Print JSON");
  nn->callback([nn_options] {
    if (const int status = bench::RunNnBench(*nn_options); status != 0) std::exit(status);
  });

  auto train_config = std::make_shared<ConfigOptions>();
  auto train_options = std::make_shared<bench::TrainBenchOptions>();
  CLI::App* train = bench->add_subcommand(
      "train",
      "Training iteration phase by phase (physics, contact geometry, observations, rewards, "
      "resets, inference, GAE, forward, backward, optimizer) for a train-expert config");
  AddConfigOptions(*train, *train_config);
  train->add_option("--iterations", train_options->iterations, "Timed iterations")
      ->check(CLI::Range(1, 100000));
  train->add_option("--warmup", train_options->warmup_iterations, "Untimed iterations first")
      ->check(CLI::Range(0, 100000));
  train->add_option("--threads", train_options->threads, "Threads")->check(CLI::Range(1, 256));
  train->add_flag("--json", train_options->json, "Print JSON");
  train->callback([train_config, train_options] {
    const auto config =
        config::Load<policy::TrainExpertConfig>(MakeLoadRequest(*train_config, "train_expert"));
    if (train_config->print_config) {
      std::cout << config::ToYaml(config);
      return;
    }
    if (const int status = bench::RunTrainBench(config, *train_options); status != 0)
      std::exit(status);
  });

  auto controller_options = std::make_shared<bench::ControllerBenchOptions>();
  CLI::App* controller = bench->add_subcommand(
      "controller",
      "MTAC controller: expert inference per control step, one expert per robot against all");
  controller->add_option("--experts", controller_options->experts, "The three expert files")
      ->delimiter(',');
  controller->add_option("--robots", controller_options->num_robots, "Robots")
      ->check(CLI::PositiveNumber);
  controller->add_option("--steps", controller_options->num_steps, "Timed control steps")
      ->check(CLI::PositiveNumber);
  controller->add_flag("--json", controller_options->json, "Print JSON");
  controller->callback([controller_options] {
    if (const int status = bench::RunControllerBench(*controller_options); status != 0)
      std::exit(status);
  });
}

}  // namespace mtac::cli
