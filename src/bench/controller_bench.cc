#include "bench/controller_bench.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "env/evaluation_config.h"
#include "env/locomotion_env.h"
#include "hrl/expert_set.h"
#include "hrl/mtac_controller.h"
#include "sim/robot_model.h"

namespace mtac::bench {
namespace {

// ms per control step of ComputeActions with every robot on one expert (argmax) or all (blend).
double TimeSelector(const std::shared_ptr<const hrl::ExpertSet>& experts,
                    const std::string& selector, const ControllerBenchOptions& o) {
  const auto model =
      std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(experts->low_level_config().sim));
  env::LocomotionEnv env(
      env::EvaluationEnvConfig(experts->low_level_config().env, o.num_robots, 1000.0, "plane"),
      model, nullptr, 1, 1);
  env.Reset();
  hrl::ControllerConfig config;
  config.selector = selector;
  config.d_min_s = config.d_max_s = 1000.0;  // one decision for the whole run
  hrl::MtacController controller(experts, config, o.num_robots, env.dt_s());
  std::vector<float> obs(static_cast<size_t>(o.num_robots) * env.observation_size());
  std::vector<float> actions(static_cast<size_t>(o.num_robots) * env.action_size());
  env.GetObservations(obs);
  std::vector<float> high(controller.high_action_size(), 0.0f);
  for (int i : controller.FindDueRobots(env, obs)) {
    for (int k = 0; k < controller.num_experts(); ++k)
      high[k] = k == i % controller.num_experts() ? 1.0f : 0.0f;
    controller.Decide(i, high);
  }
  controller.ComputeActions(env, obs, actions);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < o.num_steps; ++s) controller.ComputeActions(env, obs, actions);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e3 * seconds / o.num_steps;
}

}  // namespace

int RunControllerBench(const ControllerBenchOptions& o) {
  std::vector<std::filesystem::path> paths(o.experts.begin(), o.experts.end());
  const auto experts = std::make_shared<const hrl::ExpertSet>(hrl::LoadExperts(paths));
  const double blend_ms = TimeSelector(experts, "blend", o);
  const double argmax_ms = TimeSelector(experts, "argmax", o);
  if (o.json) {
    std::printf(
        "{\"robots\": %d, \"experts\": %d, \"blend_ms_per_step\": %.4f, "
        "\"argmax_ms_per_step\": %.4f, \"speedup\": %.3f}\n",
        o.num_robots, experts->size(), blend_ms, argmax_ms, blend_ms / argmax_ms);
  } else {
    std::printf("controller inference, %d robots, %d experts, 1 thread, %d steps\n", o.num_robots,
                experts->size(), o.num_steps);
    std::printf("  every expert on every robot (blend; argmax before 2026-12-17): %8.3f ms/step\n",
                blend_ms);
    std::printf("  each expert on its own robots only (argmax):                   %8.3f ms/step\n",
                argmax_ms);
    std::printf("  ratio: %.2fx\n", blend_ms / argmax_ms);
  }
  return 0;
}

}  // namespace mtac::bench
